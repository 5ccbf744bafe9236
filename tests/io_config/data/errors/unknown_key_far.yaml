bridge:
  spans: [{length: 30}]
solver: jacobi
