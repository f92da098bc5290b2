name: ring
description: "two robots on a ring of five places with a shortcut"
topology:
  type: graph
  moves: [Go, Back, Cut]
  cells:
    p: {Go: q, Back: t, Cut: r}
    q: {Go: r, Back: p}
    r: {Go: s, Back: q, Cut: p}
    s: {Go: t, Back: r}
    t: {Go: p, Back: s}
robots:
  - {start: p, goals: s}
  - {start: r, goals: t}
