name: no sections
turns:
  - name: "1"
    sections: []
  - name: "2"
    sections:
  - name: "3"
