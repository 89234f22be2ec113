# Scripted gaze for the Pupil Capture simulator: normalized positions
# (origin bottom-left, as Pupil's norm_pos), each held for hold_s seconds.
# Noise: jitter_deg per sample (precision), bias_deg per look (accuracy,
# 0.5-0.6 deg for Pupil Core).
looped: true
jitter_deg: 0.1
bias_deg: 0.55
segments:
  - { x: 0.50, y: 0.50, hold_s: 1.5 }
  - { x: 0.15, y: 0.85, hold_s: 0.8 }
  - { x: 0.85, y: 0.15, hold_s: 0.8 }
  - { x: 1.40, y: 0.50, hold_s: 0.5 }   # off-image glance
