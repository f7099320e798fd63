# The HIL's scripted user (handsim-pucks --scenario, tests/hil/guest-init.sh):
# the Barrett hand on the mug of the shipped configuration, approached once
# from above. The hand and object must be those of handctl.yaml, which the
# real handctl runs with; `handsim run tests/hil/grasp.yaml` runs the same
# user in lockstep on the host.
name: hil-grasp
hand: barrett
object: mug
approaches_from: [[0, 0, 1]]
seed: 1
duration_s: 40
user:
  # The guest's planner runs on one emulated CPU, tens of times slower than
  # the host's: the user stops 0.2 m above the mug's centre (where the
  # planner's approach search finds grasps) and waits there for a solution,
  # rather than at 6 cm where the palm would be in the mug.
  min_distance_m: 0.2
  approach_timeout_s: 60
  reach_timeout_s: 30
expect:
  grasp_held: true
  max_allocations_after_arm: 0
