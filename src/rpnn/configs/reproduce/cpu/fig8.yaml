# Fig. 8: box plots of total time per scenario, drawn from Table 4's records
# (reports/table4-cpu/records.jsonl; Table 4 runs first if they are absent).
table4_config: null    # null = the shipped cpu/table4.yaml
table4_out: null       # null = reports/table4-cpu
planners: [rrt-star, need-rrt-star, mpt-rrt-star, rpnn-rrt-star-paper, rpnn-rrt-star,
           informed-rrt-star,
           rpnn-informed-rrt-star, ompl-rrt-star, ompl-informed-rrt-star, ompl-bit-star]
