seastrip_module(io
  SOURCES atomic_file.cpp case_file.cpp hull_files.cpp json.cpp svg.cpp text_table.cpp wamit.cpp
  DEPENDS seastrip_motion nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS yaml-cpp assimp::assimp)
