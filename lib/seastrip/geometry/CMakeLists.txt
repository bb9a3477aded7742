seastrip_module(geometry
  SOURCES mesh.cpp section.cpp slicer.cpp hull.cpp hydrostatics.cpp parametric.cpp offsets.cpp
  DEPENDS seastrip_core)
