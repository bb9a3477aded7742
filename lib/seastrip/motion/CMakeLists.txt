seastrip_module(motion SOURCES motions.cpp DEPENDS seastrip_strip)
