hull: {mesh: a.stl}
loading: {draft: 1, kg: 1}
analysis:
  speeds: [0, 1e20]
