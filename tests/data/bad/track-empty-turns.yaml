name: no turns
turns: []
