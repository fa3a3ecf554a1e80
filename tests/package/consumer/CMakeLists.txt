# A project outside the repository that uses the installed package, as a host
# engine would: find_package, one target, nothing else of specular's.
cmake_minimum_required(VERSION 3.21)
project(specular_consumer LANGUAGES C)
find_package(SpecularReflections 0.1 CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
add_executable(specular_consumer consumer.c)
target_link_libraries(specular_consumer PRIVATE SpecularReflections::reflections Vulkan::Vulkan)
