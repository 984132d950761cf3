# A project that uses an installed springopt the way a user's project would.
cmake_minimum_required(VERSION 3.18)
project(springopt_consumer LANGUAGES CXX)
find_package(springopt ${SPRINGOPT_VERSION_WANTED} REQUIRED)  # the driver passes the version it built
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE springopt::springopt springopt::report)
