seastrip_test(test_io SOURCES test_mesh_import.cpp test_offsets.cpp test_hostile_input.cpp LINK seastrip_workflow)
seastrip_test(test_wamit SOURCES test_wamit.cpp LINK seastrip_io)
seastrip_test(test_interchange SOURCES test_interchange.cpp LINK seastrip_workflow netCDF::netcdf)
