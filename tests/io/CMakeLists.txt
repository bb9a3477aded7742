seastrip_test(test_io SOURCES test_mesh_import.cpp test_offsets.cpp LINK seastrip_workflow)
seastrip_test(test_wamit SOURCES test_wamit.cpp LINK seastrip_workflow)
seastrip_test(test_interchange SOURCES test_interchange.cpp LINK seastrip_workflow netCDF::netcdf)
seastrip_test(test_pdstrip SOURCES test_pdstrip.cpp LINK seastrip_workflow)
