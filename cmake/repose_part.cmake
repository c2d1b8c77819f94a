# The engine's parts (engine/<part>/) as static libraries, and the file lists their digests cover.
#
# repose_part(NAME DIR [PARTS part...] [LIBS lib...]): engine/DIR, public headers under
# DIR/include/repose/<folder>/, sources and private headers under DIR/src/<folder>/. A part
# compiles with its own headers and the public headers of the PARTS it links, nothing else, so a
# DEM source that reaches for a calibration header does not compile. LIBS are third-party.
function(repose_part name dir)
  cmake_parse_arguments(P "" "" "PARTS;LIBS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/src/*.cpp)
  file(GLOB_RECURSE hdrs CONFIGURE_DEPENDS ${dir}/src/*.hpp ${dir}/include/*.hpp)
  add_library(${name} STATIC ${srcs} ${hdrs})
  target_include_directories(${name} PUBLIC ${dir}/include PRIVATE ${dir}/src)
  target_link_libraries(${name} PUBLIC ${P_PARTS} ${P_LIBS})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_property(TARGET ${name} PROPERTY REPOSE_FILES ${srcs} ${hdrs})
  set_property(TARGET ${name} PROPERTY REPOSE_PARTS ${P_PARTS})
  set_property(TARGET ${name} PROPERTY REPOSE_DIR ${dir})
endfunction()

# The files of the given parts and of every part they link, recursively.
function(repose_part_files out)
  set(files "")
  set(todo ${ARGN})
  set(seen "")
  while(todo)
    list(POP_FRONT todo part)
    if(part IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${part})
    get_property(f TARGET ${part} PROPERTY REPOSE_FILES)
    get_property(p TARGET ${part} PROPERTY REPOSE_PARTS)
    list(APPEND files ${f})
    list(APPEND todo ${p})
  endwhile()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# repose_digest(NAME PARTS part... FILES file...): writes generated/digest/NAME.txt, the files
# (relative to the source tree) that engine_NAME_hash() covers: the parts, what they link, the
# command sources that drive them, and the build definition. cmake/source_identity.cmake hashes
# their contents at build time.
function(repose_digest name)
  cmake_parse_arguments(D "" "" "PARTS;FILES" ${ARGN})
  repose_part_files(files ${D_PARTS})
  file(GLOB build_files ${PROJECT_SOURCE_DIR}/cmake/*.cmake)
  list(APPEND files ${D_FILES} ${build_files} ${PROJECT_SOURCE_DIR}/CMakeLists.txt
       ${PROJECT_SOURCE_DIR}/engine/CMakeLists.txt)
  set(rel "")
  foreach(f IN LISTS files)
    file(RELATIVE_PATH r ${PROJECT_SOURCE_DIR} ${f})
    list(APPEND rel ${r})
  endforeach()
  list(REMOVE_DUPLICATES rel)
  list(SORT rel)
  string(JOIN "\n" text ${rel})
  file(WRITE ${PROJECT_BINARY_DIR}/generated/digest/${name}.txt.new "${text}\n")
  file(COPY_FILE ${PROJECT_BINARY_DIR}/generated/digest/${name}.txt.new
       ${PROJECT_BINARY_DIR}/generated/digest/${name}.txt ONLY_IF_DIFFERENT)
endfunction()
