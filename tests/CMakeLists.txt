# Test suites mirror the source folders. Each folder registers its own executables with CTest.
foreach(layer sim ${SILO_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
