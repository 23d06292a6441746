name: x
k: ? a:	|
