# Warning and sanitizer flags for the project's own targets (not for imported
# libraries, whose headers are SYSTEM includes).
add_library(hand_warnings INTERFACE)
target_compile_options(hand_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference
  -Wimplicit-fallthrough)
if(HAND_WARNINGS_AS_ERRORS)
  target_compile_options(hand_warnings INTERFACE -Werror)
endif()

if(HAND_SANITIZERS)
  add_compile_options(-fsanitize=${HAND_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HAND_SANITIZERS})
endif()
