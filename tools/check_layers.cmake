# The layering check: every #include of one of our headers ("renderer/X/...", "textures/...",
# "shadows/...") in a folder's files names its own folder or one the folder uses, directly or
# through the folders it uses. The build runs it before compiling (CMakeLists.txt); by hand:
#
#   cmake -DSOURCE_DIR=. "-DLAYERS=renderer/scene=textures,shadows|..." -P tools/check_layers.cmake
#
# LAYERS: FOLDER=USED,USED|... as mapray_folder_library declares them. STAMP, when given, is
# touched once every include is allowed. Prints each include that is not, and fails.
cmake_minimum_required(VERSION 3.22)

string(REPLACE "|" ";" layers "${LAYERS}")
set(folders "")
foreach(layer IN LISTS layers)
  string(REPLACE "=" ";" parts "${layer}")
  list(GET parts 0 folder)
  list(LENGTH parts count)
  set(uses "")
  if(count GREATER 1)
    list(GET parts 1 used)
    string(REPLACE "," ";" uses "${used}")
  endif()
  list(APPEND folders ${folder})
  string(MAKE_C_IDENTIFIER "${folder}" id)
  set(uses_${id} ${uses})
endforeach()

# The folders `folder` declares it uses, in `out`.
function(declared_uses folder out)
  string(MAKE_C_IDENTIFIER "${folder}" id)
  set(${out} ${uses_${id}} PARENT_SCOPE)
endfunction()

# The folders `folder` may include: itself, and every folder it uses, transitively.
function(allowed_folders folder out)
  set(allowed ${folder})
  declared_uses(${folder} pending)
  while(pending)
    list(POP_FRONT pending next)
    if(NOT next IN_LIST allowed)
      list(APPEND allowed ${next})
      declared_uses(${next} more)
      list(APPEND pending ${more})
    endif()
  endwhile()
  set(${out} ${allowed} PARENT_SCOPE)
endfunction()

# The folder an included path lies in: renderer/X, or the top folder (textures, shadows).
function(folder_of path out)
  string(REGEX MATCH "^renderer/[^/]+" folder "${path}")
  if(NOT folder)
    string(REGEX MATCH "^[^/]+" folder "${path}")
  endif()
  set(${out} ${folder} PARENT_SCOPE)
endfunction()

set(refused "")
foreach(folder IN LISTS folders)
  allowed_folders(${folder} allowed)
  file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/${folder}/*.h
       ${SOURCE_DIR}/${folder}/*.cpp)
  foreach(file IN LISTS files)
    file(STRINGS ${SOURCE_DIR}/${file} includes
         REGEX "^#include \"(renderer|textures|shadows)/[^\"]+\"")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
      folder_of(${included} target)
      if(NOT target IN_LIST allowed)
        declared_uses(${folder} uses)
        list(JOIN uses ", " declared)
        string(APPEND refused "  ${file} includes ${included}: ${folder} uses ${declared}\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(refused)
  message(FATAL_ERROR "includes across the layers (a folder may include only the folders it "
                      "uses, directly or through them; CMakeLists.txt declares them):\n${refused}")
endif()
if(STAMP)
  file(TOUCH ${STAMP})
endif()
