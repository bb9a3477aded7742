hull: {mesh: a.stl}
loading: {draft: 1, kg: 1}
analysis:
  headings_deg: [180, 1e308]
