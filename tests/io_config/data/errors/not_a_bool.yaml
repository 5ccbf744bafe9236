bridge:
  spans: [{length: 30}]
  ballast: yes
