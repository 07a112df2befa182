# syncarm-image: ground tool for policy images; syncarm_image_writer is the
# packing/signing library it shares with the tests.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(syncarm_image_writer STATIC image_writer.cpp)
target_link_libraries(syncarm_image_writer PUBLIC syncarm_nn nlohmann_json::nlohmann_json
                      PRIVATE syncarm_warnings)

add_executable(syncarm-image main.cpp)
target_link_libraries(syncarm-image PRIVATE syncarm_image_writer CLI11::CLI11 syncarm_warnings)
