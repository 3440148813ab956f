# Planning tasks on the HAG v2 dev set (issue #12): each goal is a list of `mage plan --goal` clauses,
# planned from the HAG's initial state. expect: plan (the manual's use case can be set up) or
# unreachable (the manual rules it out; `why` says which rule). tests/hag/test_devset.py plans every
# `plan` task and replays the plan in the simulator.

# --- De'Longhi ESAM3300 espresso machine
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: [status=running, delivery=coffee, cups=2, "coffee flavor dial=strong"], expect: plan, why: "two strong coffees from beans: flavor dial clockwise, switch on, two cup button"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: [status=running, delivery=coffee, "ground coffee function=on", "coffee quantity dial=long"], expect: plan, why: "one long coffee from pre-ground coffee (ground coffee button, then the one cup button)"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: ["hot water selection=on", "steam knob=open", "milk frother=outside"], expect: plan, why: "hot water from the frother: frother out, hot water button, steam knob open"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: ["steam knob=open", "hot water selection=off", "milk frother=outside", status=idle], expect: plan, why: "steam for a cappuccino: the steam knob opened with hot water not selected"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: ["water hardness=2", setting=none], expect: plan, why: "water hardness 2: hold the rinse button 5 s with the machine off, ground coffee button to step the lights, rinse button saves"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: ["delivery=coffee; cups=2; status=running || delivery=rinse; status=running"], expect: plan, why: "alternatives: two coffees or a rinse, once the machine has preheated (a wait)"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: ["delivery=descale before status=running", status=finished], expect: plan, why: "descaling run to its end: switch on, wait for the preheat, hold rinse 5 s, open the steam knob, wait about 30 min"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: ["grinding coarseness regulator=coarser"], expect: plan, why: "the grinder is adjusted one click, only while it grinds (a coffee is being made)"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: [status=running, delivery=coffee, cups=2, "ground coffee function=on"], expect: unreachable, why: "with pre-ground coffee only one cup can be made at a time"}
- {hag: examples/hag_v2/delonghi_esam3300.yaml, goal: [infuser=removed, status=idle], expect: unreachable, why: "the infuser comes out only with the machine off, and the service door (needed to switch on) closes only with the infuser in"}

# --- Zanussi ZDLN5521 dishwasher
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: [programme=eco, "extra power=on", status=running], expect: plan, why: "ECO with Extra Power, started by closing the door"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: ["delay=3h before status=running", programme=eco, status=running], expect: plan, why: "delay start 3 h on ECO: the countdown runs out and the programme starts by itself (wait 3 h)"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: [programme=eco, status=finished], expect: plan, why: "ECO run to its end: one wait of the programme's own length (3 h 47 min)"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: [programme=machine_care, status=running], expect: plan, why: "Machine Care: the Extra Power + AUTO chord held 3 s, close the door"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: ["programme=pre_rinse; status=running || programme=min30; status=running"], expect: plan, why: "alternatives: Pre-rinse (30 min held 3 s) or the 30 min programme, whichever is shorter"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: ["water hardness=8", mode=programmes], expect: plan, why: "water softener level 8 in setting mode (the 30 min + ECO chord for 3 s, OK, Next, OK, leave)"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: ["auto door open=off", mode=programmes], expect: plan, why: "AirDry (auto door open) switched off in setting mode (setting 4)"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: [programme=eco, delay=3h, status=delayed, "extra power=on", "end sound=on"], expect: plan, why: "end sound on in setting mode, then ECO + Extra Power with the 3 h delay"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: [programme=auto, "extra power=on"], expect: unreachable, why: "Extra Power does not apply to AUTO"}
- {hag: examples/hag_v2/zanussi_zdln5521.yaml, goal: [mode=settings, status=running], expect: unreachable, why: "setting mode is entered only with no programme running, and a programme starts only from programme selection"}

# --- DW 395 HCG microwave with grill
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: [status=running, "cook time=2min", power=100], expect: plan, why: "express cooking: each Start/Quick Start press adds 30 s at full power"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: [status=running, mode=dis2], expect: plan, why: "disinfection mode 2: Disinfect key, dial to dIS2, Start"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: ["clock hours=20", "clock minutes=30", "clock format=h24", field=none], expect: plan, why: "clock 20:30 on the 24 h clock: hold Power/Clock 3 s, press it for 24 h, hours on the dial, confirm, minutes, confirm"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: [status=finished, "menu code=10", "defrost weight=600"], expect: plan, why: "auto defrost 600 g run to its end: dial anticlockwise twice, Start, weight on the dial, Start, wait (the time follows the weight)"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: [status=running, mode=auto_cook, "menu code=3"], expect: plan, why: "auto cook menu 3 (rice)"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: [status=running, mode=microwave, power=50, "cook time=1min"], expect: plan, why: "microwave at 50 % for a minute: Power/Clock six presses, dial, Start"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: [status=running, mode=grill, "cook time=12min"], expect: plan, slow: "about 25 s on 2 shared cores (plan: 1 + 24 dial clicks + Start); the 2 min microwave task on the same dial is fast, so the planner may not jump press(dial, N) after Grill/Combi. sets the field (cause not checked)", why: "grill for 12 minutes: Grill/Combi. once, dial, Start"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: [mode=dis2, status=finished], expect: unreachable, why: "the mode goes back to standby when a programme ends"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: ["child lock=on"], expect: plan, why: "child lock: hold Stop/Cancel 3 s in standby"}
- {hag: examples/hag_v2/microwave_dw395hcg.yaml, goal: ["child lock=on", status=running], expect: unreachable, why: "the child lock is set in standby only and disables every key, Start included"}

# --- Samsung SW75V9W top-load washer
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: ["program select button=Quick", delay=5h, status=delayed], expect: plan, why: "Quick programme to finish in 5 h: Delay Start pressed until 5 h, then Start/Pause"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: ["manual course=on", "wash cycle=off", "spin cycle=off", "rinse cycle=on", rinses=3, status=running], expect: plan, why: "rinse only, raised to three rinses while rinsing"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: ["manual course=on", "wash cycle=off", "rinse cycle=off", "spin time=7min", status=running], expect: plan, why: "spin only for 7 minutes"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: ["child lock=on", status=running], expect: plan, why: "child lock during a wash: Rinse and Spin held together for 3 s"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: ["program select button=Water Saving", "water supply=cold_hot", status=running], expect: plan, why: "Water Saving with cold and hot water"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: ["program select button=Wool", "water supply=hot"], expect: unreachable, why: "Wool takes cold water only"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: [error=CL, "child lock=off"], expect: unreachable, why: "the child lock cannot be released while CL is shown"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: ["program select button=Quick", delay=5h, status=running], expect: plan, why: "Delay Start 5 h: the countdown (5 h less the wash) runs out and the wash starts by itself"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: [rinses=3, status=finished], expect: plan, why: "a third rinse added while washing makes the run longer; wait for the end"}
- {hag: examples/hag_v2/samsung_sw75v9w.yaml, goal: ["program select button=Wool; status=finished || program select button=Blanket; status=finished"], expect: plan, why: "alternatives: a Wool or a Blanket wash run to its end"}

# --- rice cooker with Hr/Min keys (hand-written panel)
- {hag: examples/hag_v2/rice_cooker_hr_min.yaml, goal: [menu=brown_rice, status=preset, "preset hours=7h", "preset minutes=30min"], expect: plan, why: "brown rice ready in 7:30: Menu, Timer, Hr held to 7, Min x3, Start (the countdown starts)"}
- {hag: examples/hag_v2/rice_cooker_hr_min.yaml, goal: [menu=white_rice, "preset hours=23h", "preset minutes=50min", status=preset], expect: plan, why: "the longest preset, 23:50 (Hr wraps after 23, Min after 50): holds, not 29 presses"}
- {hag: examples/hag_v2/rice_cooker_hr_min.yaml, goal: [menu=porridge, "preset hours=6h", status=running], expect: plan, why: "porridge ready in 6 h: the preset counts down 6 h less the 1:30 cooking, then cooking starts by itself (one wait)"}
- {hag: examples/hag_v2/rice_cooker_hr_min.yaml, goal: ["steam time=25min before status=running", menu=steam, status=keep_warm], expect: plan, why: "ordering: the steam time is 25 min when cooking starts; the cooker then keeps warm by itself (one wait)"}
- {hag: examples/hag_v2/rice_cooker_hr_min.yaml, goal: [menu=slow_cook, "slow cook hours=8h", status=running], expect: plan, why: "slow cook 8 hours: Hr edits the slow cook time once Slow cook is chosen"}
- {hag: examples/hag_v2/rice_cooker_hr_min.yaml, goal: ["menu=quick; status=running || menu=steam; status=running; steam time=10min"], expect: plan, why: "alternatives: quick rice, or steam for 10 minutes, whichever is shorter"}
- {hag: examples/hag_v2/rice_cooker_hr_min.yaml, goal: [menu=quick, status=preset], expect: unreachable, why: "Quick and Steam take no preset"}
- {hag: examples/hag_v2/rice_cooker_hr_min.yaml, goal: [status=preset, "preset hours=0h"], expect: unreachable, why: "a preset is at least one hour ahead"}

# --- keypad microwave (hand-written panel)
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: [status=running, "cook time=1min30s", power=7], expect: plan, why: "1:30 at power 7"}
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: ["cook time>=5min", status=running], expect: plan, why: "at least five minutes of cooking"}
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: [clock=8:00, "entry field=none"], expect: plan, why: "set the clock to 8:00 (Clock, 8 0 0, Clock)"}
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: [soup=turntable, status=running, "cook time=2min"], expect: plan, why: "soup inside, two minutes"}
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: ["child lock=on", status=idle], expect: plan, why: "child lock on while idle"}
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: [status=running, door=open], expect: unreachable, why: "opening the door pauses cooking"}
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: [status=finished, power=7], expect: plan, why: "30 s at power 7 cooked to the end (wait)"}
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: ["cook time=2min before status=running", status=finished], expect: plan, why: "ordering: two minutes typed before the start (not +30 s presses after it), then cooked to the end"}

# --- bread maker with a +/- delay timer (hand-written panel)
- {hag: examples/hag_v2/bread_maker.yaml, goal: [menu=5, delay=8h30min, status=delayed], expect: plan, why: "menu 5 ready in 8:30: the countdown is running"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: [menu=5, delay=8h30min, status=running], expect: plan, why: "menu 5 ready in 8:30: the countdown (8:30 less the 3:20 bake) runs out and baking starts by itself"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: [menu=2, "loaf size key=small", status=finished], expect: plan, why: "menu 2, small loaf, baked to the end: the table by menu and loaf size gives 3:30"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: ["crust key=dark before status=running", status=finished, menu=8], expect: plan, why: "ordering: the crust is chosen before baking starts, then the bake runs to its end"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: [menu=12, "crust key=dark", "loaf size key=small"], expect: plan, why: "menu 12, dark crust, 1.5 lb loaf"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: [delay=13h, status=running], expect: plan, why: "the longest delay, 13 h"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: [status=running, lid=open, delay=0s, menu=1], expect: plan, why: "the lid may be lifted once baking has started"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: [status=running, menu=3, "crust key=light"], expect: plan, why: "menu 3 with a light crust"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: [status=finished, "delay>=10min"], expect: unreachable, why: "the delay is set only before the start and is cleared when the bread is done"}

# --- dehumidifier (hand-written panel; the docs' worked example: focus, hold, hold-to-repeat, chord, event)
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["filter reminder=off"], expect: plan, why: "filter reminder reset: hold Mode 3 s (works with the unit off)"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: [mode=dry, "fan speed=high", "target humidity=35"], expect: plan, why: "Dry mode, high fan, 35 %"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["child lock=on", mode=continuous], expect: plan, why: "continuous drying, then the Timer + Power chord held 3 s"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["power=on; target humidity=80 || power=on; target humidity=30"], expect: plan, why: "alternatives: either end of the humidity range, by hold-to-repeat"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["power=on", "target humidity=65"], expect: plan, why: "switch on and raise the target to 65 %"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["timer hours=8", "timer minutes=30"], expect: plan, why: "off-timer 8 h 30 min: Timer, hours, Timer again, minutes"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["child lock=on"], expect: plan, why: "child lock: Timer and Power held together for 3 s"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["power=on", "child lock=on", "target humidity=30"], expect: plan, why: "set the lowest target, then lock the keys"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["power=on", "bucket=out"], expect: plan, why: "the unit keeps its power state with the bucket out"}
- {hag: examples/hag_v2/dehumidifier_actions.yaml, goal: ["power=on", "water level=full"], expect: unreachable, why: "a full bucket switches the unit off, and it only fills while the unit runs"}

# --- tasks the planner's bench was first written with (the two older panels)
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: ["entry field=clock", "status=running"], expect: unreachable, why: "Clock only opens the clock entry while idle, and Start only cooks with no clock entry open"}
- {hag: examples/hag_v2/keypad_microwave.yaml, goal: ["cook time>=100min"], expect: unreachable, why: "the cook time field goes up to 99:59"}
- {hag: examples/hag_v2/bread_maker.yaml, goal: ["delay=1h", "status=finished"], expect: unreachable, why: "the program's end sets the delay to 0:00, and the timer keys only work while idle"}
