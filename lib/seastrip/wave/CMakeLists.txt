seastrip_module(wave SOURCES dispersion.cpp spectrum.cpp statistics.cpp DEPENDS seastrip_core)
