# handctl configuration for the Barrett BH8-282 with a Flock of Birds tracker.
# Installed to /etc/handctl/handctl.yaml. Units are SI (m, rad, s, N·m);
# poses are {xyz: [x, y, z], rpy: [roll, pitch, yaw]} (metres, radians; rpy
# as in URDF: fixed axes, roll about x, then pitch about y, then yaw about z;
# both keys optional, default 0), X_AB = pose of frame B in frame A.
# Unknown keys are errors; optional keys show their defaults.

hand:
  # Planner hand model: barrett, human, dlr, robonaut or a .yaml/.urdf path.
  # Its DOFs must be hand.dofs below, by name and in order (checked at start).
  model: barrett
  # Folder holding hands/ for the built-in models. Default: $HANDCTL_MODELS_DIR,
  # else /usr/share/handctl/models next to the installed binary, else the
  # build tree's models/.
  # models_dir: /usr/share/handctl/models
  # Torque limit of the hand's own close-with-torque-stop, and its ceiling.
  close_torque_nm: 0.4
  max_close_torque_nm: 0.6
  # Planner hand frame in the wrist (tracker-mounting) frame.
  X_WristHand: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  # Order matters: targets and feedback use it. The names are the hand
  # model's (and the Barrett actuator's). Barrett ranges: spread 0..180 deg,
  # fingers 0..140 deg (inner link).
  dofs:
    - name: spread
      min_rad: 0.0
      max_rad: 3.1416
      open_rad: 0.0
      opens_with_distance: false   # the spread keeps the grasp's value
      max_velocity_rad_s: 1.0
      max_acceleration_rad_s2: 20.0
      max_step_rad: 0.01
    - name: f1
      min_rad: 0.0
      max_rad: 2.4435
      open_rad: 0.0
      max_velocity_rad_s: 2.0
      max_acceleration_rad_s2: 40.0
      max_step_rad: 0.02
    - name: f2
      min_rad: 0.0
      max_rad: 2.4435
      open_rad: 0.0
      max_velocity_rad_s: 2.0
      max_acceleration_rad_s2: 40.0
      max_step_rad: 0.02
    - name: f3
      min_rad: 0.0
      max_rad: 2.4435
      open_rad: 0.0
      max_velocity_rad_s: 2.0
      max_acceleration_rad_s2: 40.0
      max_step_rad: 0.02

can:
  interface: can0                  # or cannelloni:REMOTE_PORT[:LOCAL_PORT] (loopback UDP)

tracker:
  port: /dev/ttyUSB0
  baud: 115200
  format: position-angles          # or position-matrix
  range_in: 36                     # transmitter range: 36, 72 or 144 inches
  # Wrist frame in the sensor frame (how the bird is mounted on the hand).
  X_SensorWrist: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  # The wrist estimate the controller acts on (firmware/wrist_filter.hpp): an
  # adaptive constant-velocity Kalman filter whose measurement noise is
  # estimated from the stream itself, so clean input passes without lag.
  filter:
    enabled: true
    acceleration_density_m2_per_s3: 0.5        # white acceleration of the wrist
    angular_acceleration_density_rad2_per_s3: 20.0
    noise_time_constant_s: 0.5                 # the noise estimate's averaging time
    max_gap_s: 0.25                            # a longer silence starts it again

input:
  device: /dev/input/by-id/usb-button-event-kbd
  close_key: KEY_C
  open_key: KEY_O

# The user's posture channels (off by default): one or two continuous inputs
# (an EMG amplitude, a trigger, a joystick axis) that steer the finger
# posture in the eigengrasp space. handctl reads them from an evdev device's
# absolute axes, normalised by the range the kernel reports (0 at its minimum,
# 1 at its maximum); handsim's scenarios script them. A reading that is NaN is
# ignored, one outside [0, 1] clamped (both counted); a channel with no valid
# reading for stale_after_s is dead and wishes nothing (the planner then
# works as without it). Each channel maps linearly onto one eigengrasp's
# amplitude (0 -> amplitude_at_0, 1 -> amplitude_at_1; unset: the
# eigengrasp's min / max). For the Barrett, channel 0 picks the grasp type
# by the spread (eigengrasp 0, spread = 1.13 rad + amplitude): 0 is spread 0,
# F1 and F2 side by side against F3 (the power grasp); 1 is spread 180 deg,
# F1 facing F2 (the pinch). Channel 1, if the device has a second axis,
# closes the three fingers together (eigengrasp 1): -0.6 is each finger at
# 25 deg, 1.6 at 98 deg (the full range, -1.3 to 2.8, runs from flat to
# fully closed, where no grasp of most objects lies).
posture_channel:
  enabled: false
  device: /dev/input/by-id/usb-emg-adapter-event-joystick
  channels:
    - {axis: ABS_Z, eigengrasp: 0, amplitude_at_0: -1.13, amplitude_at_1: 2.01}
    - {axis: ABS_RZ, eigengrasp: 1, amplitude_at_0: -0.6, amplitude_at_1: 1.6}
  stale_after_s: 0.1
  smoothing_time_constant_s: 0.05  # first-order low-pass of each channel
  max_rate_per_s: 2.0              # slew limit, channel units per second
  planner_weight: 2.0              # stage-1 energy per squared channel span off the wish
  selection_weight: 1.0            # pre-shape choice: distance units per channel span off

object:
  # A built-in object (flask, mug, book, bottle, airplane, glass, sphere, box,
  # cylinder; they bring their support obstacles) or a mesh file path.
  mesh: mug
  scale: 1.0                       # mesh files only (e.g. 0.001 for millimetres)
  X_WorldObject: {xyz: [0.5, 0, 0], rpy: [0, 0, 0]}

# Tracker transmitter in the world frame.
X_WorldTracker: {xyz: [0, 0, 0], rpy: [0, 0, 0]}

rt:
  rate_hz: 500

watchdogs:
  tracker_silent_s: 0.1     # longer silence: hold the posture, refuse to close
  planner_stall_s: 1.0      # older planner heartbeat: keep the last solution, report
  max_overruns_per_s: 5     # more RT overruns within one second: fault

# After a latched fault (a puck or the bus lost): pressing "open" this many
# times within within_s clears the fault and re-arms, but only once the hand
# answers again and the tracker streams; the fingers then open slowly from
# where they are. Refused otherwise (logged with the reason).
recovery:
  enabled: true
  open_presses: 3
  within_s: 2.0

interaction:
  open_distance_m: 0.2      # fully open at this wrist-to-grasp distance (GraspIt!: 200 mm)
  max_distance: 1.0         # solutions farther by the approach distance are dropped
  hysteresis: 0.1
  tie_tolerance: 0.02
  angle_scale_rad: 0.7854   # pi/4 of rotation counts as distance 1
  lateral_scale_m: 0.05     # 50 mm sideways counts as distance 1
  order_tolerance_rad: 0.02
  close_settle_s: 0.1
  close_timeout_s: 3.0
  reopen_distance_m: 0.05   # after "open", move this far before pre-shaping again

planner:
  tester_threads: 1         # stage-2 closing testers (thread planner_stage2_tester)
  seed: 1
  slice_s: 0.2              # wrist pose re-read, solutions re-ranked at most this far apart
  tester_idle_search: true  # testers search on their own while stage 1 has nothing for them
  hold_check: true  # every accepted grasp is lift-tested before it is offered

threads:
  rt_loop: {policy: fifo, priority: 80, cpu: 0, stack_kib: 256}
  planner_stage1: {policy: other, cpu: 1}
  planner_stage2_tester: {policy: other, cpu: 1}
  logger: {policy: other}
