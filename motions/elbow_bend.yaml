# The paper's Fig. 8: the right arm curls from straight to full flexion (about 140°), forearm
# supinated as in a biceps curl, the fist clenched (grip 1). k = 1.0; `--set body.k=1.5` gives the
# thick-muscle variant.
muscletrace: 1
name: elbow_bend
fps: 24
frames: 1-31
interpolation: smooth
body:
  model: default
  k: 1.0
keys:
  - frame: 1
    pose:
      shoulder_r: {flexion: 5, abduction: 8}
      shoulder_l: {abduction: 8}   # the free arm hangs relaxed (at 0° its hand sinks into the thigh)
      elbow_r: {flexion: 0, pronation: -70}
      wrist_r: {flexion: 0, grip: 1}
  - frame: 31
    pose:
      shoulder_r: {flexion: 12, abduction: 8}
      elbow_r: {flexion: 140, pronation: -75}
      wrist_r: {flexion: 15, grip: 1}
