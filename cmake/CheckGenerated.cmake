# cmake -DDIR=dir -DFILES="a.idl;b.idl" [-DSUFFIX=.cxx] -P CheckGenerated.cmake
# Fails the build when a code generator reported success but wrote nothing.
if(NOT SUFFIX)
  set(SUFFIX .cxx)
endif()
foreach(idl IN LISTS FILES)
  get_filename_component(stem ${idl} NAME_WE)
  if(NOT EXISTS "${DIR}/${stem}${SUFFIX}")
    message(FATAL_ERROR "code generation wrote no ${DIR}/${stem}${SUFFIX} for ${idl}")
  endif()
endforeach()
