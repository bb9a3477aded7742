# Wigley model 1 of Journee (1992), TU Delft report 909, at model scale in fresh water.
name: wigley-1
hull:
  offsets: wigley-1.offsets
loading:
  draft: 0.1875
  kg: 0.11
  gyration: {roll: 0.12, pitch: 0.75, yaw: 0.75}
environment: {rho: 1000, g: 9.81}
analysis:
  method: closefit
  strips: 40
  omega: {from: 2.0, to: 14.0, count: 61}
  headings_deg: [180]
  speeds: [0.0, 1.085, 1.628]   # Fn = 0, 0.2, 0.3 (U = Fn sqrt(g L))
