seastrip_module(strip SOURCES strip_theory.cpp DEPENDS seastrip_section)
