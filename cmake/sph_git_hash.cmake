# Writes OUT, a header defining SPH_GIT_HASH: the commit of the source tree SRC (12 hex digits),
# with "-dirty" if tracked files differ from it, or "unknown" outside a git checkout. Run at every
# build (libsph/CMakeLists.txt), so run.json names the build's commit, not the configure-time one;
# OUT is rewritten only when the text changes, so an unchanged hash recompiles nothing.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY "${SRC}" OUTPUT_VARIABLE hash
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT hash)
  set(hash "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD --
    WORKING_DIRECTORY "${SRC}" RESULT_VARIABLE dirty ERROR_QUIET)
  if(dirty)
    set(hash "${hash}-dirty")
  endif()
endif()
file(WRITE "${OUT}.tmp" "#define SPH_GIT_HASH \"${hash}\"\n")
execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${OUT}.tmp" "${OUT}")
file(REMOVE "${OUT}.tmp")
