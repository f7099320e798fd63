# The soak's one-minute version for CI, meant for --realtime (real clock,
# real threads; the realtime soak test runs it so): repeated approach /
# close / lift / open cycles. The process's resident memory may grow at most
# 1 MiB after the first 20 s, and the RT thread allocates nothing after
# arming. The ten-minute run is soak_ten_minutes.yaml. The soak judges
# memory and allocation, so the overrun budget is raised: on a shared VM
# the host stalls the RT thread (29.6 ms once in the ten-minute run), and
# the default 5 per second would latch a fault and end the soak early;
# the overruns are still counted and reported.
name: soak-one-minute
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1], [0.3, 0, 1], [0, 0.3, 1]]
seed: 7
duration_s: 60
controller: {watchdogs: {max_overruns_per_s: 100}}
user:
  cycles: 1000
expect:
  max_allocations_after_arm: 0
  max_rss_growth_kib: 1024
  rss_warm_up_s: 20
