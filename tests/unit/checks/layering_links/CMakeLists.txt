# A tiny project for toolchain/checks/layering.cmake: fsw/ and sim/ folders
# whose fsw targets link what CASE says (good: only allowed items; bad: a sim
# target, a raw library and an imported target). test_layering_links.py
# configures it both ways.
cmake_minimum_required(VERSION 3.25)
project(layering_links NONE)
include(${LAYERING_MODULE})
add_subdirectory(sim)
add_subdirectory(fsw)
syncarm_check_fsw_links(${CMAKE_CURRENT_SOURCE_DIR}/fsw ALLOW ext_allowed
                        ALLOW_FOR fsw_model=ext_special)
