# Warning and sanitizer flags for the project's own targets (not for imported
# libraries, whose headers are SYSTEM includes).
add_library(hand_warnings INTERFACE)
target_compile_options(hand_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference
  -Wimplicit-fallthrough)
# In a unity batch, a class of one file with a member of another file's
# anonymous-namespace type is one translation unit, so GCC's ODR warning for
# headers does not apply. And GCC 12 at -O3 (the cross presets) inlines
# std::string's operator+ deeper in a batch and warns -Wrestrict about it
# (GCC bug 105329, a false positive in libstdc++'s _M_replace); the same
# files build without it one at a time, as the host preset shows.
if(HAND_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hand_warnings INTERFACE -Wno-subobject-linkage -Wno-restrict)
endif()
if(HAND_WARNINGS_AS_ERRORS)
  target_compile_options(hand_warnings INTERFACE -Werror)
endif()

if(HAND_SANITIZERS)
  add_compile_options(-fsanitize=${HAND_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HAND_SANITIZERS})
endif()

# libFuzzer builds (host-fuzz preset): all project code carries coverage
# instrumentation, so the fuzzer is guided by the parser under test and not
# only by its entry point; the fuzz targets add -fsanitize=fuzzer themselves
# (tests/CMakeLists.txt, hand_add_fuzzer).
if(HAND_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HAND_BUILD_FUZZERS needs clang (libFuzzer); CMAKE_CXX_COMPILER is "
                        "${CMAKE_CXX_COMPILER} (${CMAKE_CXX_COMPILER_ID}); use the host-fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
