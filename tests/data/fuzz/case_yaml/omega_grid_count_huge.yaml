hull: {mesh: a.stl}
loading: {draft: 1, kg: 1}
analysis:
  omega: {from: 0.1, to: 2, count: 9999999}
