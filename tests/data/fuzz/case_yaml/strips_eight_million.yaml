hull: {mesh: a.stl}
loading: {draft: 1, kg: 1}
analysis:
  strips: 8000000
