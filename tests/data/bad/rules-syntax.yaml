name: syntax
speed:
  basis: measured_max
   factor: 1
