# Example motion: the right arm rises and waves (elbow swings the forearm side to side).
# Angles in degrees; each DOF is its own channel (keys set only what they name, holding outside).
muscletrace: 1
name: example_wave
fps: 24
frames: 1-24
interpolation: smooth
body:
  model: default
  k: 1.0
keys:
  - frame: 1
    pose:
      clavicle_r: {elevation: 0}
      shoulder_r: {abduction: 8, rotation: 0}   # arms hanging relaxed, a little out from the
      shoulder_l: {abduction: 8}                # sides (at 0° the hands sink into the thighs)
      elbow_r: {flexion: 10}
  - frame: 7                     # arm up and out, upper arm turned outward, forearm pointing up
    pose:
      clavicle_r: {elevation: 15}
      shoulder_r: {abduction: 100, rotation: -80}
      elbow_r: {flexion: 85}
      head: {rotation: 0}
  - frame: 10
    pose:
      elbow_r: {flexion: 60}
  - frame: 13
    pose:
      elbow_r: {flexion: 110}
  - frame: 16
    pose:
      elbow_r: {flexion: 60}
  - frame: 19
    pose:
      elbow_r: {flexion: 110}
  - frame: 22
    pose:
      elbow_r: {flexion: 60}
  - frame: 24
    pose:
      elbow_r: {flexion: 85}
      head: {rotation: -10}      # a glance towards the waving hand at the end
