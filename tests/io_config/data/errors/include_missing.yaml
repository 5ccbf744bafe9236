bridge:
  include: nowhere.yaml
