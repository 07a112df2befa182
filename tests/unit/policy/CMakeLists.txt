# Ground training chain (issue 6): Python tests driven by ctest.

# The shipped image: the flight engine reproduces its actor (golden from export.py).
file(GLOB _shipped ${PROJECT_SOURCE_DIR}/policy/images/*.img)
foreach(img IN LISTS _shipped)
  get_filename_component(_name ${img} NAME_WE)
  get_filename_component(_dir ${img} DIRECTORY)
  add_test(NAME policy_image_golden_${_name}
           COMMAND $<TARGET_FILE:syncarm-policy-check> --image ${img} --golden ${_dir}/${_name}.golden.bin
                   --public ${PROJECT_SOURCE_DIR}/tests/data/keys/policy_test.pub --tol 1e-5)
  set_tests_properties(policy_image_golden_${_name} PROPERTIES LABELS unit)
endforeach()

# Full training of the shipped policy (about 25-45 min on 2 cores): label slow,
# opt-in (toolchain/syncarm test leaves it out unless asked: -L slow).
add_test(NAME policy_train_full
         COMMAND ${PROJECT_SOURCE_DIR}/policy/train/train_shipped.sh ${CMAKE_BINARY_DIR}/policy-train-full
                 ${CMAKE_BINARY_DIR})
set_tests_properties(policy_train_full PROPERTIES LABELS slow TIMEOUT 10800)

find_package(Python 3.11 EXACT COMPONENTS Interpreter)
if(NOT TARGET syncarm_env OR NOT Python_FOUND)
  syncarm_unrunnable_test(policy_smoke
    "needs Python 3.11 and the syncarm_env module (python3-dev, pybind11-dev, python3-torch: toolchain/bootstrap --python, then re-configure)"
    "unit;python")
  return()
endif()
# SYNCARM_PYTHON: /usr/bin/python3 (Debian's torch, numpy), set in sim/python.
set(_syncarm_py ${Python_EXECUTABLE})
if(SYNCARM_PYTHON)
  set(_syncarm_py ${SYNCARM_PYTHON})
endif()
add_test(NAME policy_smoke
         COMMAND ${_syncarm_py} ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.py --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(policy_smoke PROPERTIES LABELS "unit;python" TIMEOUT 300)

