name: fault-row
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
duration_s: 2.5
planner: {stage1_steps_per_slice: 1000, tests_per_slice: 2, corrupt_at_s: 0.6, corrupt_with: huge, stall_at_s: 1.2}
tracker: {garbage_s: [[0.6, 2.5]], wrong_baud_s: [[1.0, 1.5]], wrong_baud_ratio: 12}
can: {puck_late_at_s: 0.6, late_puck: 2, late_reply_s: 0.012, error_passive_at_s: 1.0, error_burst_at_s: 0.7, error_burst_count: 20, foreign_frames_at_s: 0.6, foreign_frame_count: 200}
expect: {lifecycle: fault, fault_reason: actuator_not_answering, max_reaction_s: 0.015, max_rss_growth_kib: 1024, rss_warm_up_s: 20}
