# File formats only: readers and writers of meshes, offset tables, scatter
# diagrams and the hydrodynamic database. No format runs physics; none takes
# the prepared case (that is the workflow layer's, above this one).
seastrip_module(io
  SOURCES text_input.cpp staged_files.cpp mesh_files.cpp mesh_formats.cpp offset_files.cpp scatter_file.cpp contour_file.cpp
          database.cpp labelled_dataset.cpp capytaine_dataset.cpp wamit.cpp netcdf.cpp pdstrip_input.cpp
  DEPENDS seastrip_motion seastrip_operability
  PRIVATE_DEPENDS assimp::assimp ${CMAKE_DL_LIBS})
# netCDF (and HDF5 under it) is opened by the netCDF writer when it first
# writes, not linked (io/netcdf.cpp says why): its headers only, and the
# library's SONAME to open.
target_include_directories(seastrip_io PRIVATE
  $<TARGET_PROPERTY:netCDF::netcdf,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:PkgConfig::HDF5,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(seastrip_io PRIVATE SEASTRIP_NETCDF_LIBRARY="$<TARGET_SONAME_FILE_NAME:netCDF::netcdf>")
