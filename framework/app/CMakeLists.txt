add_executable(oobleck main.cpp CommandLine.cpp)
target_compile_definitions(oobleck PRIVATE OOBLECK_VERSION="${PROJECT_VERSION}")
target_link_libraries(oobleck PRIVATE oobleck_framework oobleck_modules oobleck_boundaries oobleck_bench oobleck_options spdlog::spdlog)
set_target_properties(oobleck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
