# A 100 x 20 m box at 5 m draft: the verification hull (barge closed forms).
name: box-100x20x5
hull:
  mesh: box.stl
loading:
  draft: 5.0
  kg: 5.0
  gyration: {roll: 7.0, pitch: 25.0, yaw: 25.0}
analysis:
  method: halfcircle
  strips: 40
  omega: {from: 0.1, to: 2.0, count: 96}
  headings_deg: [180, 90]
  speeds: [0.0]
