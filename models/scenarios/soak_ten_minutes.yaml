# Soak: 10 minutes of approach / close / lift / open cycles over three
# approach directions. In lockstep (the soak test), less planner work per
# slice so the run takes a few minutes of wall time; zero allocations after
# arming and no overruns (on the loop's clock) are required. With --realtime
# (toolchain/soak-realtime.sh) the same 10 minutes on the real clock and
# threads. Either way the process's resident memory may grow at most 1 MiB
# after the first minute.
name: soak-ten-minutes
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1], [0.3, 0, 1], [0, 0.3, 1]]
seed: 7
duration_s: 600
user:
  cycles: 1000
planner:
  stage1_steps_per_slice: 1000
  tests_per_slice: 2
expect:
  max_allocations_after_arm: 0
  max_overruns: 0
  max_rss_growth_kib: 1024
  rss_warm_up_s: 60
  min_grasps_held: 1   # the lift test passes for few of the planner's grasps (see README)
