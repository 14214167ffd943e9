# A robot program built against an installed Graspwright (docs/library.md):
#   cmake -S docs/examples -B example-build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build example-build
cmake_minimum_required(VERSION 3.25)
project(GraspwrightExamples LANGUAGES CXX)
find_package(Graspwright 0.1 REQUIRED)
add_executable(query_database query_database.cpp)
target_link_libraries(query_database PRIVATE Graspwright::model)
