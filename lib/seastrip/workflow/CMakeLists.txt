# The case workflow: reading and validating a case, preparing it, running it,
# and the post-processing every front end needs, one function per user job
# returning typed results. Above io (it reads the files a case names) and
# barge (the closed forms beside the strip engine).
seastrip_module(workflow
  SOURCES case_file.cpp prepared_case.cpp run.cpp validity.cpp barge.cpp response.cpp operability.cpp report.cpp
  DEPENDS seastrip_io seastrip_barge seastrip_drift yaml-cpp)
