# A project outside gvdx that uses the installed gvdx (tests/install/install_test.sh): the GVD
# engine and an explorer through find_package(gvdx CONFIG).
cmake_minimum_required(VERSION 3.25)
project(gvdx_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gvdx 0.1 CONFIG REQUIRED)
foreach(target gvdx::core gvdx::grid gvdx::gvd gvdx::explore gvdx::config gvdx::sim gvdx::io
               gvdx::viz gvdx::ompl gvdx::bench)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "find_package(gvdx) gave no ${target}")
  endif()
endforeach()

add_executable(gvdx_consumer main.cpp)
target_link_libraries(gvdx_consumer PRIVATE gvdx::core)
