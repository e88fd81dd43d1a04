# The paper's Fig. 10: a nunchaku swing, k = 1.5, 24 fps, frames 1-128 (5.3 s). The right hand
# holds stick A (the fist closed round it, grip 1); stick B and the chain are simulated
# (muscletrace/props/nunchaku.py), so only the body is keyed here. From a right-lead stance with the
# free fist chambered at the left hip:
#   1-14    ready, the nunchaku hanging from the right fist, then a wind-up to the high right;
#   16-80   figure-eight passes in front of the body: the fist runs a lying figure eight (two
#           lobes, 16 frames per figure eight), the held stick pointing out along its path, so the
#           free stick whips round in diagonal loops left and right of the body; the trunk turns
#           with every pass and the weight shifts from foot to foot;
#   80-93   an over-the-shoulder swing: the fist drops low in front, then drives up past the right
#           shoulder and stops beside the neck; the free stick flies up over the shoulder (89-92)
#           and falls down the back (92-97), the chain over the trapezius;
#   97-108  the catch under the arm: the fist stays in front of the shoulder, the held stick
#           pointing up and back past the neck, while the elbow comes down and in; the chain slides
#           over the shoulder and the free stick, hanging down the back, drops into the back of the
#           armpit, where the upper arm closes on it against the ribs. At frame 108 it touches
#           both, and is caught there (the prop's `catch`: from then on it rides with the arm);
#   108-128 the trunk settles back into the stance, the nunchaku held: one stick up by the head
#           in the fist, the chain over the shoulder, the other stick tucked under the arm.
# Frames 1-80 were solved with the feet planted (the legs take the weight shift) and the right arm
# reaching its fist targets, every 2 frames during the swings; the shoulder swing's end pose by
# the same solver (the ferrule of the held stick at the neck, the stick pointing up and back); the
# two keys of the catch (101, 105) by a search over the arm's angles with the simulation in the
# loop, for a free stick that ends pressed between the upper arm and the chest.
muscletrace: 1
name: nunchaku
fps: 24
frames: 1-128
interpolation: smooth
body:
  model: default
  k: 1.5
keys:
  - frame: 1
    pose:
      root: {translation: [0.000, -0.060, 0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 12.9, abduction: -4.1, rotation: 10}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 103, pronation: -14.4}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -4.6, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 10
    pose:
      root: {translation: [0.000, -0.060, 0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 14.3, abduction: -2.1, rotation: 12.3}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 106.8, pronation: -18.7}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -5.2, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 14
    pose:
      root: {translation: [0.000, -0.060, 0.000], rotation: [0, 11.8, 0]}
      lumbar: {flexion: 5, rotation: -2.8}
      thorax: {flexion: 4, rotation: -2}
      neck: {flexion: 4, rotation: -1.2}
      head: {flexion: 6, rotation: 3.2}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 41.4, abduction: 25.3, rotation: 3.4}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 109.2, pronation: -45.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -15.6, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.8, abduction: 12.9, rotation: -18.1}
      hip_l: {flexion: 11.5, abduction: 15.3, rotation: -25.4}
      knee_r: {flexion: 37.3}
      knee_l: {flexion: 37.3}
      ankle_r: {dorsiflexion: 9.7, inversion: 3.6}
      ankle_l: {dorsiflexion: 20.2, inversion: 8.5}
  - frame: 16
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 54.5, abduction: -19.8, rotation: -44.1}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 99.1, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -46.1, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 18
    pose:
      root: {translation: [0.020, -0.060, -0.005], rotation: [0, 11, 0]}
      lumbar: {flexion: 5, rotation: -3.5}
      thorax: {flexion: 4, rotation: -2.5}
      neck: {flexion: 4, rotation: -0.1}
      head: {flexion: 6, rotation: 4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 61.7, abduction: 40, rotation: 90}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 83.4, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -16.8, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.7, abduction: 13.8, rotation: -16.8}
      hip_l: {flexion: 11.6, abduction: 14.2, rotation: -26.5}
      knee_r: {flexion: 36.1}
      knee_l: {flexion: 38.2}
      ankle_r: {dorsiflexion: 8.4, inversion: 5}
      ankle_l: {dorsiflexion: 21.4, inversion: 7.2}
  - frame: 20
    pose:
      root: {translation: [0.000, -0.060, -0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 68.1, abduction: 28.1, rotation: 74.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 98.2, pronation: -89}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -29.7, deviation: -18.7, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 22
    pose:
      root: {translation: [-0.020, -0.060, 0.005], rotation: [0, 19, 0]}
      lumbar: {flexion: 5, rotation: 3.5}
      thorax: {flexion: 4, rotation: 2.5}
      neck: {flexion: 4, rotation: -11.9}
      head: {flexion: 6, rotation: -4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 94.8, abduction: 11.4, rotation: 90}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 87, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -35.2, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23, abduction: 14.7, rotation: -25.3}
      hip_l: {flexion: 14, abduction: 14.9, rotation: -17.7}
      knee_r: {flexion: 38.6}
      knee_l: {flexion: 36.5}
      ankle_r: {dorsiflexion: 11.7, inversion: 2.6}
      ankle_l: {dorsiflexion: 18.4, inversion: 9.5}
  - frame: 24
    pose:
      root: {translation: [-0.029, -0.060, 0.008], rotation: [0, 20.6, 0]}
      lumbar: {flexion: 5, rotation: 4.9}
      thorax: {flexion: 4, rotation: 3.5}
      neck: {flexion: 4, rotation: -14.4}
      head: {flexion: 6, rotation: -5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 46.7, abduction: -30, rotation: 19.6}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 73.9, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -44.4, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 22.5, abduction: 14.8, rotation: -27.1}
      hip_l: {flexion: 14.4, abduction: 15.1, rotation: -15.9}
      knee_r: {flexion: 39.1}
      knee_l: {flexion: 35.9}
      ankle_r: {dorsiflexion: 12.4, inversion: 2}
      ankle_l: {dorsiflexion: 17.7, inversion: 10.1}
  - frame: 26
    pose:
      root: {translation: [-0.020, -0.060, 0.005], rotation: [0, 19, 0]}
      lumbar: {flexion: 5, rotation: 3.5}
      thorax: {flexion: 4, rotation: 2.5}
      neck: {flexion: 4, rotation: -11.9}
      head: {flexion: 6, rotation: -4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 26.9, abduction: -21.5, rotation: 26.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 79.1, pronation: -71.4}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -43.9, deviation: -13.2, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23, abduction: 14.7, rotation: -25.3}
      hip_l: {flexion: 14, abduction: 14.9, rotation: -17.7}
      knee_r: {flexion: 38.6}
      knee_l: {flexion: 36.5}
      ankle_r: {dorsiflexion: 11.7, inversion: 2.6}
      ankle_l: {dorsiflexion: 18.4, inversion: 9.5}
  - frame: 28
    pose:
      root: {translation: [-0.000, -0.060, 0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 28.6, abduction: -3.6, rotation: 27.7}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 118.6, pronation: -62.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -33.7, deviation: -15.9, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 30
    pose:
      root: {translation: [0.020, -0.060, -0.005], rotation: [0, 11, 0]}
      lumbar: {flexion: 5, rotation: -3.5}
      thorax: {flexion: 4, rotation: -2.5}
      neck: {flexion: 4, rotation: -0.1}
      head: {flexion: 6, rotation: 4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 49.3, abduction: 5.5, rotation: -1.6}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 120.9, pronation: -77.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -51.2, deviation: -24.4, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.7, abduction: 13.8, rotation: -16.8}
      hip_l: {flexion: 11.6, abduction: 14.2, rotation: -26.5}
      knee_r: {flexion: 36.1}
      knee_l: {flexion: 38.2}
      ankle_r: {dorsiflexion: 8.4, inversion: 5}
      ankle_l: {dorsiflexion: 21.4, inversion: 7.2}
  - frame: 32
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 54.8, abduction: -20, rotation: -44.5}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 99.2, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -46.1, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 34
    pose:
      root: {translation: [0.020, -0.060, -0.005], rotation: [0, 11, 0]}
      lumbar: {flexion: 5, rotation: -3.5}
      thorax: {flexion: 4, rotation: -2.5}
      neck: {flexion: 4, rotation: -0.1}
      head: {flexion: 6, rotation: 4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 61.7, abduction: 40, rotation: 90}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 83.4, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -16.8, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.7, abduction: 13.8, rotation: -16.8}
      hip_l: {flexion: 11.6, abduction: 14.2, rotation: -26.5}
      knee_r: {flexion: 36.1}
      knee_l: {flexion: 38.2}
      ankle_r: {dorsiflexion: 8.4, inversion: 5}
      ankle_l: {dorsiflexion: 21.4, inversion: 7.2}
  - frame: 36
    pose:
      root: {translation: [0.000, -0.060, -0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 68.1, abduction: 28.1, rotation: 74.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 98.2, pronation: -89}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -29.7, deviation: -18.7, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 38
    pose:
      root: {translation: [-0.020, -0.060, 0.005], rotation: [0, 19, 0]}
      lumbar: {flexion: 5, rotation: 3.5}
      thorax: {flexion: 4, rotation: 2.5}
      neck: {flexion: 4, rotation: -11.9}
      head: {flexion: 6, rotation: -4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 94.8, abduction: 11.4, rotation: 90}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 87, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -35.2, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23, abduction: 14.7, rotation: -25.3}
      hip_l: {flexion: 14, abduction: 14.9, rotation: -17.7}
      knee_r: {flexion: 38.6}
      knee_l: {flexion: 36.5}
      ankle_r: {dorsiflexion: 11.7, inversion: 2.6}
      ankle_l: {dorsiflexion: 18.4, inversion: 9.5}
  - frame: 40
    pose:
      root: {translation: [-0.029, -0.060, 0.008], rotation: [0, 20.6, 0]}
      lumbar: {flexion: 5, rotation: 4.9}
      thorax: {flexion: 4, rotation: 3.5}
      neck: {flexion: 4, rotation: -14.4}
      head: {flexion: 6, rotation: -5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 46.7, abduction: -30, rotation: 19.6}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 73.9, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -44.4, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 22.5, abduction: 14.8, rotation: -27.1}
      hip_l: {flexion: 14.4, abduction: 15.1, rotation: -15.9}
      knee_r: {flexion: 39.1}
      knee_l: {flexion: 35.9}
      ankle_r: {dorsiflexion: 12.4, inversion: 2}
      ankle_l: {dorsiflexion: 17.7, inversion: 10.1}
  - frame: 42
    pose:
      root: {translation: [-0.020, -0.060, 0.005], rotation: [0, 19, 0]}
      lumbar: {flexion: 5, rotation: 3.5}
      thorax: {flexion: 4, rotation: 2.5}
      neck: {flexion: 4, rotation: -11.9}
      head: {flexion: 6, rotation: -4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 26.9, abduction: -21.5, rotation: 26.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 79.1, pronation: -71.4}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -43.9, deviation: -13.2, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23, abduction: 14.7, rotation: -25.3}
      hip_l: {flexion: 14, abduction: 14.9, rotation: -17.7}
      knee_r: {flexion: 38.6}
      knee_l: {flexion: 36.5}
      ankle_r: {dorsiflexion: 11.7, inversion: 2.6}
      ankle_l: {dorsiflexion: 18.4, inversion: 9.5}
  - frame: 44
    pose:
      root: {translation: [-0.000, -0.060, 0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 28.6, abduction: -3.6, rotation: 27.7}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 118.6, pronation: -62.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -33.7, deviation: -15.9, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 46
    pose:
      root: {translation: [0.020, -0.060, -0.005], rotation: [0, 11, 0]}
      lumbar: {flexion: 5, rotation: -3.5}
      thorax: {flexion: 4, rotation: -2.5}
      neck: {flexion: 4, rotation: -0.1}
      head: {flexion: 6, rotation: 4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 49.3, abduction: 5.5, rotation: -1.6}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 120.9, pronation: -77.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -51.2, deviation: -24.4, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.7, abduction: 13.8, rotation: -16.8}
      hip_l: {flexion: 11.6, abduction: 14.2, rotation: -26.5}
      knee_r: {flexion: 36.1}
      knee_l: {flexion: 38.2}
      ankle_r: {dorsiflexion: 8.4, inversion: 5}
      ankle_l: {dorsiflexion: 21.4, inversion: 7.2}
  - frame: 48
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 54.8, abduction: -20, rotation: -44.5}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 99.2, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -46.1, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 50
    pose:
      root: {translation: [0.020, -0.060, -0.005], rotation: [0, 11, 0]}
      lumbar: {flexion: 5, rotation: -3.5}
      thorax: {flexion: 4, rotation: -2.5}
      neck: {flexion: 4, rotation: -0.1}
      head: {flexion: 6, rotation: 4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 61.7, abduction: 40, rotation: 90}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 83.4, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -16.8, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.7, abduction: 13.8, rotation: -16.8}
      hip_l: {flexion: 11.6, abduction: 14.2, rotation: -26.5}
      knee_r: {flexion: 36.1}
      knee_l: {flexion: 38.2}
      ankle_r: {dorsiflexion: 8.4, inversion: 5}
      ankle_l: {dorsiflexion: 21.4, inversion: 7.2}
  - frame: 52
    pose:
      root: {translation: [0.000, -0.060, -0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 68.1, abduction: 28.1, rotation: 74.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 98.2, pronation: -89}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -29.7, deviation: -18.7, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 54
    pose:
      root: {translation: [-0.020, -0.060, 0.005], rotation: [0, 19, 0]}
      lumbar: {flexion: 5, rotation: 3.5}
      thorax: {flexion: 4, rotation: 2.5}
      neck: {flexion: 4, rotation: -11.9}
      head: {flexion: 6, rotation: -4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 94.8, abduction: 11.4, rotation: 90}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 87, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -35.2, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23, abduction: 14.7, rotation: -25.3}
      hip_l: {flexion: 14, abduction: 14.9, rotation: -17.7}
      knee_r: {flexion: 38.6}
      knee_l: {flexion: 36.5}
      ankle_r: {dorsiflexion: 11.7, inversion: 2.6}
      ankle_l: {dorsiflexion: 18.4, inversion: 9.5}
  - frame: 56
    pose:
      root: {translation: [-0.029, -0.060, 0.008], rotation: [0, 20.6, 0]}
      lumbar: {flexion: 5, rotation: 4.9}
      thorax: {flexion: 4, rotation: 3.5}
      neck: {flexion: 4, rotation: -14.4}
      head: {flexion: 6, rotation: -5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 46.7, abduction: -30, rotation: 19.6}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 73.9, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -44.4, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 22.5, abduction: 14.8, rotation: -27.1}
      hip_l: {flexion: 14.4, abduction: 15.1, rotation: -15.9}
      knee_r: {flexion: 39.1}
      knee_l: {flexion: 35.9}
      ankle_r: {dorsiflexion: 12.4, inversion: 2}
      ankle_l: {dorsiflexion: 17.7, inversion: 10.1}
  - frame: 58
    pose:
      root: {translation: [-0.020, -0.060, 0.005], rotation: [0, 19, 0]}
      lumbar: {flexion: 5, rotation: 3.5}
      thorax: {flexion: 4, rotation: 2.5}
      neck: {flexion: 4, rotation: -11.9}
      head: {flexion: 6, rotation: -4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 26.9, abduction: -21.5, rotation: 26.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 79.1, pronation: -71.4}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -43.9, deviation: -13.2, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23, abduction: 14.7, rotation: -25.3}
      hip_l: {flexion: 14, abduction: 14.9, rotation: -17.7}
      knee_r: {flexion: 38.6}
      knee_l: {flexion: 36.5}
      ankle_r: {dorsiflexion: 11.7, inversion: 2.6}
      ankle_l: {dorsiflexion: 18.4, inversion: 9.5}
  - frame: 60
    pose:
      root: {translation: [-0.000, -0.060, 0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 28.6, abduction: -3.6, rotation: 27.7}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 118.6, pronation: -62.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -33.7, deviation: -15.9, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 62
    pose:
      root: {translation: [0.020, -0.060, -0.005], rotation: [0, 11, 0]}
      lumbar: {flexion: 5, rotation: -3.5}
      thorax: {flexion: 4, rotation: -2.5}
      neck: {flexion: 4, rotation: -0.1}
      head: {flexion: 6, rotation: 4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 49.3, abduction: 5.5, rotation: -1.6}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 120.9, pronation: -77.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -51.2, deviation: -24.4, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.7, abduction: 13.8, rotation: -16.8}
      hip_l: {flexion: 11.6, abduction: 14.2, rotation: -26.5}
      knee_r: {flexion: 36.1}
      knee_l: {flexion: 38.2}
      ankle_r: {dorsiflexion: 8.4, inversion: 5}
      ankle_l: {dorsiflexion: 21.4, inversion: 7.2}
  - frame: 64
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 54.8, abduction: -20, rotation: -44.5}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 99.2, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -46.1, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 66
    pose:
      root: {translation: [0.020, -0.060, -0.005], rotation: [0, 11, 0]}
      lumbar: {flexion: 5, rotation: -3.5}
      thorax: {flexion: 4, rotation: -2.5}
      neck: {flexion: 4, rotation: -0.1}
      head: {flexion: 6, rotation: 4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 61.7, abduction: 40, rotation: 90}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 83.4, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -16.8, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.7, abduction: 13.8, rotation: -16.8}
      hip_l: {flexion: 11.6, abduction: 14.2, rotation: -26.5}
      knee_r: {flexion: 36.1}
      knee_l: {flexion: 38.2}
      ankle_r: {dorsiflexion: 8.4, inversion: 5}
      ankle_l: {dorsiflexion: 21.4, inversion: 7.2}
  - frame: 68
    pose:
      root: {translation: [-0.000, -0.060, 0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 68.1, abduction: 28.1, rotation: 74.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 98.2, pronation: -89}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -29.7, deviation: -18.7, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 70
    pose:
      root: {translation: [-0.020, -0.060, 0.005], rotation: [0, 19, 0]}
      lumbar: {flexion: 5, rotation: 3.5}
      thorax: {flexion: 4, rotation: 2.5}
      neck: {flexion: 4, rotation: -11.9}
      head: {flexion: 6, rotation: -4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 94.8, abduction: 11.4, rotation: 90}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 87, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -35.2, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23, abduction: 14.7, rotation: -25.3}
      hip_l: {flexion: 14, abduction: 14.9, rotation: -17.7}
      knee_r: {flexion: 38.6}
      knee_l: {flexion: 36.5}
      ankle_r: {dorsiflexion: 11.7, inversion: 2.6}
      ankle_l: {dorsiflexion: 18.4, inversion: 9.5}
  - frame: 72
    pose:
      root: {translation: [-0.029, -0.060, 0.008], rotation: [0, 20.6, 0]}
      lumbar: {flexion: 5, rotation: 4.9}
      thorax: {flexion: 4, rotation: 3.5}
      neck: {flexion: 4, rotation: -14.4}
      head: {flexion: 6, rotation: -5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 46.7, abduction: -30, rotation: 19.6}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 73.9, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -44.4, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 22.5, abduction: 14.8, rotation: -27.1}
      hip_l: {flexion: 14.4, abduction: 15.1, rotation: -15.9}
      knee_r: {flexion: 39.1}
      knee_l: {flexion: 35.9}
      ankle_r: {dorsiflexion: 12.4, inversion: 2}
      ankle_l: {dorsiflexion: 17.7, inversion: 10.1}
  - frame: 74
    pose:
      root: {translation: [-0.020, -0.060, 0.005], rotation: [0, 19, 0]}
      lumbar: {flexion: 5, rotation: 3.5}
      thorax: {flexion: 4, rotation: 2.5}
      neck: {flexion: 4, rotation: -11.9}
      head: {flexion: 6, rotation: -4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 26.9, abduction: -21.5, rotation: 26.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 79.1, pronation: -71.4}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -43.9, deviation: -13.2, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23, abduction: 14.7, rotation: -25.3}
      hip_l: {flexion: 14, abduction: 14.9, rotation: -17.7}
      knee_r: {flexion: 38.6}
      knee_l: {flexion: 36.5}
      ankle_r: {dorsiflexion: 11.7, inversion: 2.6}
      ankle_l: {dorsiflexion: 18.4, inversion: 9.5}
  - frame: 76
    pose:
      root: {translation: [-0.000, -0.060, 0.000], rotation: [0, 15, 0]}
      lumbar: {flexion: 5, rotation: 0}
      thorax: {flexion: 4, rotation: 0}
      neck: {flexion: 4, rotation: -6}
      head: {flexion: 6, rotation: 0}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 28.6, abduction: -3.6, rotation: 27.7}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 118.6, pronation: -62.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -33.7, deviation: -15.9, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 23.9, abduction: 14.3, rotation: -21.1}
      hip_l: {flexion: 12.8, abduction: 14.6, rotation: -22.1}
      knee_r: {flexion: 37.5}
      knee_l: {flexion: 37.5}
      ankle_r: {dorsiflexion: 10.1, inversion: 3.7}
      ankle_l: {dorsiflexion: 20, inversion: 8.3}
  - frame: 78
    pose:
      root: {translation: [0.020, -0.060, -0.005], rotation: [0, 11, 0]}
      lumbar: {flexion: 5, rotation: -3.5}
      thorax: {flexion: 4, rotation: -2.5}
      neck: {flexion: 4, rotation: -0.1}
      head: {flexion: 6, rotation: 4}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 49.3, abduction: 5.5, rotation: -1.6}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 120.9, pronation: -77.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -51.2, deviation: -24.4, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.7, abduction: 13.8, rotation: -16.8}
      hip_l: {flexion: 11.6, abduction: 14.2, rotation: -26.5}
      knee_r: {flexion: 36.1}
      knee_l: {flexion: 38.2}
      ankle_r: {dorsiflexion: 8.4, inversion: 5}
      ankle_l: {dorsiflexion: 21.4, inversion: 7.2}
  - frame: 80
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 54.8, abduction: -20, rotation: -44.5}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 99.2, pronation: -90}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -46.1, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 84
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 25, abduction: 5, rotation: 0}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 40, pronation: -60}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: 0, deviation: -20, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 89
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 80, abduction: 10, rotation: -10}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 95, pronation: -55}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: -20, deviation: -30, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 93
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 61, abduction: 28.8, rotation: -9.2}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 145.6, pronation: -50.4}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: 19.1, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 97
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 61, abduction: 28.8, rotation: -9.2}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 145.6, pronation: -50.4}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: 19.1, deviation: -35, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 101
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 64.4, abduction: 33.3, rotation: -11.1}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 146.4, pronation: -53.7}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: 32.3, deviation: -34.7, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 105
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 50.2, abduction: 27.6, rotation: -17.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 147.4, pronation: -51.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: 44.2, deviation: -30.2, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 110
    pose:
      root: {translation: [0.029, -0.060, -0.008], rotation: [0, 9.4, 0]}
      lumbar: {flexion: 5, rotation: -4.9}
      thorax: {flexion: 4, rotation: -3.5}
      neck: {flexion: 4, rotation: 2.4}
      head: {flexion: 6, rotation: 5.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 50.2, abduction: 27.6, rotation: -17.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 147.4, pronation: -51.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: 44.2, deviation: -30.2, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 25, abduction: 13.6, rotation: -15}
      hip_l: {flexion: 11.2, abduction: 13.9, rotation: -28.3}
      knee_r: {flexion: 35.3}
      knee_l: {flexion: 38.4}
      ankle_r: {dorsiflexion: 7.5, inversion: 5.5}
      ankle_l: {dorsiflexion: 21.9, inversion: 6.6}
  - frame: 120
    pose:
      root: {translation: [0.000, -0.060, 0.000], rotation: [0, 13.4, 0]}
      lumbar: {flexion: 5, rotation: -1.4}
      thorax: {flexion: 4, rotation: -1}
      neck: {flexion: 4, rotation: -3.6}
      head: {flexion: 6, rotation: 1.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 50.2, abduction: 27.6, rotation: -17.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 147.4, pronation: -51.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: 44.2, deviation: -30.2, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.4, abduction: 13.6, rotation: -19.5}
      hip_l: {flexion: 12.1, abduction: 14.9, rotation: -23.7}
      knee_r: {flexion: 37.4}
      knee_l: {flexion: 37.4}
      ankle_r: {dorsiflexion: 9.9, inversion: 3.7}
      ankle_l: {dorsiflexion: 20.1, inversion: 8.4}
  - frame: 128
    pose:
      root: {translation: [0.000, -0.060, 0.000], rotation: [0, 13.4, 0]}
      lumbar: {flexion: 5, rotation: -1.4}
      thorax: {flexion: 4, rotation: -1}
      neck: {flexion: 4, rotation: -3.6}
      head: {flexion: 6, rotation: 1.6}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {protraction: -5}
      shoulder_r: {flexion: 50.2, abduction: 27.6, rotation: -17.9}
      shoulder_l: {flexion: -25, abduction: 22, rotation: 10}
      elbow_r: {flexion: 147.4, pronation: -51.8}
      elbow_l: {flexion: 105, pronation: -60}
      wrist_r: {flexion: 44.2, deviation: -30.2, grip: 1}
      wrist_l: {grip: 1}
      hip_r: {flexion: 24.4, abduction: 13.6, rotation: -19.5}
      hip_l: {flexion: 12.1, abduction: 14.9, rotation: -23.7}
      knee_r: {flexion: 37.4}
      knee_l: {flexion: 37.4}
      ankle_r: {dorsiflexion: 9.9, inversion: 3.7}
      ankle_l: {dorsiflexion: 20.1, inversion: 8.4}
props:
  - nunchaku: {hand: right, stick_length: 0.30, stick_radius: 0.0125, chain_length: 0.10,
               catch: {frame: 108, joint: shoulder_r}}
