hull: {mesh: a.stl}
loading: {draft: 1, kg: 1}
analysis:
  omega: [0.5, 1e6]
