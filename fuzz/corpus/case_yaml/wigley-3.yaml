# Wigley model 3 of Journee (1992), TU Delft report 909, at model scale in fresh water.
name: wigley-3
hull:
  mesh: wigley-3.stl
loading:
  draft: 0.1875
  # KG 0.170 m: the report's particulars for model III (p. 2), as transcribed by
  # 5777-wq/OpenHull tests/test_wigley_anchor.py (commit f20d423e, REPORT) and
  # Ma, Duan & Song (2005), Ocean Eng. 32, Table 1. GMt is then -0.010 m
  # (unstable in roll; the tests were in head seas, heave and pitch free).
  kg: 0.170
  gyration: {roll: 0.12, pitch: 0.75, yaw: 0.75}
environment: {rho: 1000, g: 9.81}
analysis:
  method: closefit
  strips: 40
  omega: {from: 2.0, to: 14.0, count: 61}
  headings_deg: [180]
  speeds: [0.0, 1.085, 1.628]   # Fn = 0, 0.2, 0.3 (U = Fn sqrt(g L))
