# Writes OUT with the commit the sources are at (the abbreviated hash, "-dirty" with local
# changes; tags are excluded so that it stays a hash; "unknown" without git). Run at every build; OUT is rewritten only when the commit changes, so only
# build_info.cpp recompiles, and only then.
# Usage: cmake -DSOURCE_DIR=... -DOUT=... [-DGIT=...] -P write_git_commit.cmake
set(commit "unknown")
if(GIT)
  execute_process(COMMAND ${GIT} describe --always --dirty --exclude=* WORKING_DIRECTORY ${SOURCE_DIR}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND out)
    set(commit "${out}")
  endif()
endif()
set(text "#define QUAKERAIL_GIT_COMMIT \"${commit}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
