# What people and scripts read: text tables, each result's text and JSON
# form, SVG plots and the HTML report. Formats results it is given; runs no
# physics and writes no files.
seastrip_module(presentation
  SOURCES text_table.cpp json.cpp svg.cpp report.cpp barge.cpp case_text.cpp response.cpp operability.cpp
  DEPENDS seastrip_workflow nlohmann_json::nlohmann_json)
