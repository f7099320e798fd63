# hal/: abstract device interfaces and value types; standard library only.
add_library(hal INTERFACE)
target_include_directories(hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(hal INTERFACE cxx_std_20)
