# The standard North Sea barge (300 x 90 x 20 ft) of the seed report's kind,
# loaded with deck cargo. See README.md in this folder for the sources.
name: north-sea-barge
hull:
  mesh: barge.stl
loading:
  draft: 4.0
  kg: 6.7
  gyration: {roll: 9.6, pitch: 22.86, yaw: 22.86}
environment: {rho: 1025, g: 9.81}
analysis:
  method: closefit
  strips: 40
  omega: {from: 0.2, to: 2.0, count: 60}
  headings_deg: [180, 135, 90]
  speeds: [0.0]
  roll_damping: {critical_fraction: 0.05}
points:
  - {name: deck corner fwd port, x: 45.72, y: 13.715, z: 2.10}
  - {name: cargo centre, x: 0.0, y: 0.0, z: 5.0}
