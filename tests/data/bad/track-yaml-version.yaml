%YAML 9.9
---
# an unsupported YAML version: refused with its position
name: x
turns: []
