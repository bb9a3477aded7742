hull: {mesh: a.stl}
loading: {draft: 1e300, kg: 1}
