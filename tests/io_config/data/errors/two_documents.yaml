bridge: {}
---
simulation: {}
