# Compile options applied to hstsim's own targets only (not to dependencies).
add_library(hstsim_project_options INTERFACE)
target_compile_options(hstsim_project_options INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>)
if(HSTSIM_SANITIZE)
  target_compile_options(hstsim_project_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(hstsim_project_options INTERFACE -fsanitize=address,undefined)
endif()
