# silo_store: the HDF5 run file (run.h5) writer and reader. HDF5 through CMake's FindHDF5 (the serial
# 1.10 build; pkg-config's `hdf5` points at the MPI build once VTK is installed, see STACK.md). HL: the
# dimension scales (H5DS*): the imported target hdf5::hdf5_hl is the serial libhdf5_hl.so (HDF5::HDF5 does
# not include it, and pkg-config would name the MPI one).
find_package(HDF5 REQUIRED COMPONENTS C HL)

add_library(silo_store STATIC
  dataset_notes.cpp
  h5_util.cpp
  store_cut_back.cpp
  store_probe.cpp
  store_reader.cpp
  store_writer.cpp
)
target_include_directories(silo_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)  # the project root
# Public headers use only sim/ structs (header-only) and the standard library; HDF5 stays private.
target_link_libraries(silo_store PRIVATE hdf5::hdf5_hl HDF5::HDF5)
