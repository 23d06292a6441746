name: 'it''''''''''''s'
