name: syntax
turns: [1, 2
state: x
