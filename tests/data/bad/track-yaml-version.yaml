%YAML 9.9
---
# an unsupported YAML version: refused with its position (issue 9, 8)
name: x
turns: []
