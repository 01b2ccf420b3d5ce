quantization:
  counts_per_turn:
  - 3686400
  - 3686400
  - 3686400
  - 2534400
  - 2534400
  - 2534400
