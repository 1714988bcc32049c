# Warnings and sanitizers as INTERFACE targets that each layer links.
add_library(diaphane_warnings INTERFACE)
target_compile_options(diaphane_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_library(diaphane_sanitizers INTERFACE)
if(DIAPHANE_SANITIZE)
    target_compile_options(diaphane_sanitizers INTERFACE
        -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(diaphane_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
