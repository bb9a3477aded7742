seastrip_module(wave SOURCES dispersion.cpp spectrum.cpp DEPENDS seastrip_core)
