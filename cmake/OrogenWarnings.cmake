# orogen_project_target(TARGET): warnings-as-errors and the floating-point rules every project target
# follows. -ffp-contract=off keeps every SIMD target and the scalar path bit-identical (no FMA fusion).
function(orogen_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -ffp-contract=off)
  # GCC 12 reports false -Wrestrict errors inside libstdc++ for `"literal" + std::string` at -O3
  # (GCC bug 105329); the warning is unusable on Debian 12's compiler.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(OROGEN_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Sanitizer flags also apply to libraries so that ASan sees every allocation of project code.
if(OROGEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
