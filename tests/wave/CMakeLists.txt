seastrip_test(test_wave SOURCES test_dispersion.cpp LINK seastrip_wave)
