# The Embree reference's tests live in tests/reflection/reference/, beside the
# other reflection tests, but are registered from here so that folder's
# CMakeLists (owned by the solver work) stays untouched.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../reflection/reference ${CMAKE_CURRENT_BINARY_DIR}/reflection_reference)
