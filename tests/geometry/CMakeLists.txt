seastrip_test(test_geometry SOURCES test_mesh.cpp test_slicer.cpp test_hydrostatics.cpp test_offsets.cpp LINK seastrip_geometry)
