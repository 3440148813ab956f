# Planner tasks on the hand-written HAG v2 panels, read by `python bench/bench_plan_v2.py`: each a HAG, a
# goal (`mage plan --goal` clauses), the verdict expected (plan | unreachable) and why, in words.
# The dev-set helper extends this list with the real appliances' tasks; keep the format.
- hag: examples/hag_v2/keypad_microwave.yaml
  goal: ["cook time=1min30s", "status=running"]
  expect: plan
  why: "Start/+30 Sec three times: 30 s on the first press, 30 s more on each further press while cooking"
- hag: examples/hag_v2/keypad_microwave.yaml
  goal: ["cook time=86min40s", "power=3", "status=running"]
  expect: plan
  why: "Power Level seven times (10 down to 3), Time Cook, 8 6 4 0, Start: Stop/Clear would reset the power"
- hag: examples/hag_v2/keypad_microwave.yaml
  goal: ["entry field=clock", "status=running"]
  expect: unreachable
  why: "Clock only opens the clock entry while idle, and Start only cooks with no clock entry open"
- hag: examples/hag_v2/keypad_microwave.yaml
  goal: ["cook time>=100min"]
  expect: unreachable
  why: "the cook time field goes up to 99:59"
- hag: examples/hag_v2/bread_maker.yaml
  goal: ["delay=5h", "menu=4", "status=running"]
  expect: plan
  why: "Menu three times, Timer + thirty times (10-minute steps), Start"
- hag: examples/hag_v2/bread_maker.yaml
  goal: ["delay=1h", "status=finished"]
  expect: unreachable
  why: "the program's end sets the delay to 0:00, and the timer keys only work while idle"
