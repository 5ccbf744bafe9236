bridge:
  include: parts/bad_spans.yaml
