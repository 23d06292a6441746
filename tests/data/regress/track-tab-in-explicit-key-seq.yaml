turns:
  - ? a:	? c:
