# expect: :7: (yaml): did not find expected ',' or '}' while parsing a flow mapping
name: bad
seed: 1
duration_s: 10
arena: {x_mm: [0, 1000], y_mm: [0, 1000]}
robots: [ {id: 1
