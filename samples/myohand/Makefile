# The real hand in batch: MyoHand (rig-import --mjcf) and a folder of MyoDM clips (.mot, from
# `make realdata`), a chain, a network and a rig per finger, and per clip and finger a replayed
# clip, an activation table, a plot and a tracking report, with the constant-activation
# baseline's report beside it; and the whole hand (every finger of FINGERS in one rig, a chain
# each) replayed per clip by the fingers' networks together. Runs in parallel under make -j;
# only what changed is rebuilt.
#
#   make -C samples/myohand -j2                       every clip, every finger, the whole hand
#   make -C samples/myohand -j2 hand                  the whole hand only (and the networks it needs)
#   make -C samples/myohand -j2 FINGERS=index CLIPS="phone_lift train_play1"
#   make -C samples/myohand summary                   the reports as one table
#   make -C samples/myohand -j2 report                the batch as one page: OUT/report/index.html
#   make -C samples/myohand check-report              that page in headless Chromium (make check-report)
#   make -C samples/myohand -j2 grasp                 every clip's grasp: the object in the replay
#   make -C samples/myohand grasp-summary             the grasps' reports as one table
#   make -C samples/myohand -j2 grasp-myosuite PYTHON=...   the grasps' excitations in MyoSuite
#
# Everything made from the clips goes to OUT, outside the source tree (the clips derive from
# the GRAB capture, research use only: never commit them or anything made from them).
# See README.md here for the settings and why.

DATA ?= $(or $(SINEW_DATA),$(HOME)/.cache/sinew/myosuite-2.12.2)
OUT ?= $(DATA)/batch
BIN ?= $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../../build/bin)
MODEL := $(DATA)/myo_sim/hand/myohand.xml
MOT := $(DATA)/mot

# The clips: every table in $(MOT), or the names given.
CLIPS ?= $(basename $(notdir $(wildcard $(MOT)/*.mot)))
FINGERS ?= index middle ring little thumb
# The clips each finger's network learns from, chosen before training (README.md): first the
# one with the finger's joints inside their ranges and most motion (for the ring and little
# fingers, which no clip keeps inside their ranges, the one least outside), then the two next
# by motion (path length of the finger's joint angles) among those inside the ranges without
# jumps, or else the two without jumps with the fewest values past, leaving out the index
# finger's five test clips. TRAIN="CLIP..." sets them all.
train_index := cylindersmall_inspect1 cylindersmall_lift alarmclock_see1
train_middle := spheresmall_pass1 spheresmall_inspect1 mug_drink3
train_ring := pyramidmedium_pass1 cubelarge_pass1 watch_pass1
train_little := watch_pass1 spheresmall_lift airplane_lift
train_thumb := train_play1 stapler_staple1 stapler_staple2
ifdef TRAIN
$(foreach f,$(FINGERS),$(eval train_$(f) := $(TRAIN)))
endif
# A finger's training clips as its chains (.vec).
training_vecs = $(foreach c,$(train_$(1)),$(OUT)/$(1)/$(c).vec)

# Per finger: its fingertip body, and the rig joints of its chain (metacarpal first).
tip_index := distph2
tip_middle := distph3
tip_ring := distph4
tip_little := distph5
tip_thumb := distal_thumb
chain_index := secondmc,mcp2,pm2_flexion,md2_flexion
chain_middle := thirdmc,mcp3,pm3_flexion,md3_flexion
chain_ring := fourthmc,mcp4,pm4_flexion,md4_flexion
chain_little := fifthmc,mcp5,pm5_flexion,md5_flexion
chain_thumb := trapezium,cmc,mp_flexion,ip_flexion
# The --chain options of a folder's clips: a finger's own chain, or the whole hand's, one per
# finger in FINGERS order.
chain_options = $(foreach f,$(if $(filter hand,$(1)),$(FINGERS),$(1)),--chain $(chain_$(f)))

RIG_OPTIONS ?= --max-vertices 64
TRAIN_OPTIONS ?= --teacher --teacher-rounds 6 --teacher-rollouts 8 --teacher-noise 0.3 --teacher-ridge 1e-4 \
  --inputs coordinates --network-outputs accelerations --relative-window --velocity-feedback --spacing 1 --lead 1 \
  --hidden 0 --input-scaling none --threshold-genes --init-sigma 0.05 --seed 1
# The evolution that fine-tunes each finger's taught network, in generations (1: the taught
# network alone), chosen from measurement (docs/decisions/fine-tuning-generations.md: it buys
# the thumb, ring and index fingers 2.5, 2 and 0.4 mm, the middle and little fingers nothing);
# GENERATIONS=N sets all five.
generations_index := 32
generations_middle := 1
generations_ring := 32
generations_little := 1
generations_thumb := 32
GENERATIONS ?=
# The muscle model of every training and replay: via-point (sinew's, the default) or native
# (MyoHand's own muscles, computed by MuJoCo; README.md here, "MyoHand's own muscles").
MUSCLE_MODEL ?= via-point
THREADS ?= 1
BASE := --base rig-rest --muscle-model $(MUSCLE_MODEL)

.PHONY: all hand rigs networks track training-inputs summary report check-report grasp grasp-summary grasp-myosuite clean
.DELETE_ON_ERROR:
.SECONDEXPANSION:

# The whole hand is part of `all` when FINGERS names several fingers (a hand of one finger is
# that finger's rig again).
all: $(foreach f,$(FINGERS),$(foreach c,$(CLIPS),$(OUT)/$(f)/$(c).report $(OUT)/$(f)/$(c).constant.report)) \
  $(if $(word 2,$(FINGERS)),hand)
hand: $(foreach c,$(CLIPS),$(OUT)/hand/$(c).report)
rigs: $(foreach f,$(FINGERS),$(OUT)/rigs/$(f).rig) $(OUT)/rigs/hand.rig
networks: $(foreach f,$(FINGERS),$(OUT)/$(f)/network.net)
# What bench-train_batch reads (`make bench`): the rigs, each finger's training chains, and the
# whole hand's chains of each finger's first training clip.
training-inputs: rigs $(foreach f,$(FINGERS),$(call training_vecs,$(f))) \
  $(foreach f,$(FINGERS),$(OUT)/hand/$(firstword $(train_$(f))).vec)
# Computed muscle control (simulate --track) of every clip and finger: what the muscles can do,
# with the torque they could not give frame by frame (CLIP.track.sto).
track: $(foreach f,$(FINGERS),$(foreach c,$(CLIPS),$(OUT)/$(f)/$(c).track.report))

$(MODEL):
	@echo "myohand: no model at $(MODEL): run 'make realdata' first (or set DATA)" >&2; exit 1

# One rig per finger: the kinematic base (wrist, carpals, metacarpals 2-5) and that finger.
$(OUT)/rigs/%.rig: $(MODEL) $(BIN)/rig-import
	@mkdir -p $(@D)
	$(BIN)/rig-import mjcf $(MODEL) -o $@ --fingers $(tip_$*) --end-effector $(tip_$*) $(RIG_OPTIONS) \
	  --report $(OUT)/rigs/$*.report

# The whole hand: the kinematic base and every finger of FINGERS, an end effector (a chain)
# per finger, in FINGERS order.
$(OUT)/rigs/hand.rig: $(MODEL) $(BIN)/rig-import
	@mkdir -p $(@D)
	$(BIN)/rig-import mjcf $(MODEL) -o $@ $(foreach f,$(FINGERS),--fingers $(tip_$(f)) --end-effector $(tip_$(f))) \
	  $(RIG_OPTIONS) --report $(OUT)/rigs/hand.report

# The clip as the finger's chain (the whole hand's: a chain per finger), its wrist moving the base.
$(OUT)/%.vec: $(BIN)/mocap-to-vectors
	@mkdir -p $(@D)
	$(BIN)/mocap-to-vectors $(MOT)/$(notdir $*).mot --rig $(OUT)/rigs/$(patsubst %/,%,$(dir $*)).rig \
	  $(call chain_options,$(patsubst %/,%,$(dir $*))) -o $@ 2> $@.warnings

# The finger's network, trained on its clips, with the training's wall time.
$(OUT)/%/network.net: $(OUT)/rigs/%.rig $$(call training_vecs,$$*) $(BIN)/train-controller
	start=$$(date +%s.%N); \
	$(BIN)/train-controller $(OUT)/rigs/$*.rig $(call training_vecs,$*) $(BASE) $(TRAIN_OPTIONS) --threads $(THREADS) \
	  --generations $(or $(GENERATIONS),$(generations_$*)) -q -o $@.part --log $(OUT)/$*/fitness.csv --plot $(OUT)/$*/fitness.svg && \
	echo "$$(date +%s.%N) $$start" | awk '{ printf "%.1f\n", $$1 - $$2 }' > $(OUT)/$*/training.seconds && mv $@.part $@

# The baseline: the best constant activations on the same clips (train-controller --baseline,
# its one short generation of training thrown away: the network's options do not change it).
$(OUT)/%/constant.sto: $(OUT)/rigs/%.rig $$(call training_vecs,$$*) $(BIN)/train-controller
	$(BIN)/train-controller $(OUT)/rigs/$*.rig $(call training_vecs,$*) $(BASE) --threads $(THREADS) \
	  --generations 1 --population 2 -q -o $@.net --baseline $@ && rm $@.net

# Per clip: the replay by the network (clip, activations, plot, report, tracking plot, and the
# GLB with the capture's ghost that the report page plays), and by the constant baseline (report).
# One run makes them all (a pattern rule's targets are made together).
$(OUT)/%.report $(OUT)/%.tracking.svg $(OUT)/%.glb: $(OUT)/%.vec $(BIN)/simulate
	$(BIN)/simulate $(OUT)/rigs/$(patsubst %/,%,$(dir $*)).rig --network $(OUT)/$(dir $*)network.net --motion $< $(BASE) \
	  -o $(OUT)/$*.replay.vec --activations-out $(OUT)/$*.activations.sto --plot $(OUT)/$*.activations.svg --report $(OUT)/$*.report \
	  --tracking-plot $(OUT)/$*.tracking.svg --gltf $(OUT)/$*.glb
$(OUT)/%.constant.report: $(OUT)/%.vec $(BIN)/simulate
	$(BIN)/simulate $(OUT)/rigs/$(patsubst %/,%,$(dir $*)).rig --activations $(OUT)/$(dir $*)constant.sto --motion $< $(BASE) \
	  -o $(OUT)/$*.constant.vec --report $@

# The dependencies pattern rules cannot spell: every .vec on its finger's rig and its clip,
# every report on its finger's network or baseline.
define finger_rules
$(foreach c,$(sort $(CLIPS) $(train_$(1))),$(OUT)/$(1)/$(c).vec): $(OUT)/$(1)/%.vec: $(MOT)/%.mot $(OUT)/rigs/$(1).rig
$(foreach c,$(CLIPS),$(OUT)/$(1)/$(c).report): $(OUT)/$(1)/network.net
$(foreach c,$(CLIPS),$(OUT)/$(1)/$(c).constant.report): $(OUT)/$(1)/constant.sto
endef
$(foreach f,$(FINGERS),$(eval $(call finger_rules,$(f))))

# Per clip the whole hand's replay by the fingers' networks together, each driving its own
# chain (in FINGERS order) and muscles: clip, activations, plot, report, tracking plot, GLB.
$(foreach c,$(CLIPS),$(OUT)/hand/$(c).vec): $(OUT)/hand/%.vec: $(MOT)/%.mot $(OUT)/rigs/hand.rig
$(OUT)/hand/%.report $(OUT)/hand/%.tracking.svg $(OUT)/hand/%.glb: $(OUT)/hand/%.vec $(OUT)/rigs/hand.rig \
  $(foreach f,$(FINGERS),$(OUT)/$(f)/network.net) $(BIN)/simulate
	$(BIN)/simulate $(OUT)/rigs/hand.rig $(foreach f,$(FINGERS),--network $(OUT)/$(f)/network.net) --motion $< $(BASE) \
	  -o $(OUT)/hand/$*.replay.vec --activations-out $(OUT)/hand/$*.activations.sto \
	  --plot $(OUT)/hand/$*.activations.svg --report $(OUT)/hand/$*.report \
	  --tracking-plot $(OUT)/hand/$*.tracking.svg --gltf $(OUT)/hand/$*.glb

# Per finger its training clip and wall time, then per clip the trained network's errors
# (report) and the constant baseline's (constant.report).
$(OUT)/%.track.report: $(OUT)/%.vec $(BIN)/simulate
	$(BIN)/simulate $(OUT)/rigs/$(patsubst %/,%,$(dir $*)).rig --track --motion $< $(BASE) \
	  -o $(OUT)/$*.track.vec --track-log $(OUT)/$*.track.sto --report $@

# Grasps: per clip, the whole hand in MyoDM's table-top scene with the clip's object (a rig per
# object: rig-import mjcf SCENE --root lunate --object OBJECT, the skin, the object and the table
# as the scene has them), its base carried by the clip's arm coordinates (grasp/CLIP.mot: the
# hand's joints and ARTx..ARRz, which the rig's base joints read); the object free from its
# captured first pose, measured against object/CLIP.sto. Per clip the tracker (GRASP_OPTIONS: its
# contact term) and, beside it, zero activations (the hand limp, the base still carried) and the
# captured pose held rigidly (--hold-capture: every joint put at the tracker's target each step),
# and the grasp network: the whole hand's, taught by the tracker on the GRASP_TRAIN clips
# (TRAIN_OPTIONS, the taught network alone; train-controller replays them without their objects),
# replayed on every clip with its object (CLIP.network.report; grasp-summary counts its own clips
# apart).
SCENES := $(DATA)/myosuite/envs/myo/assets/hand
GRASP_OPTIONS ?= --contact-term none
GRASP_TRAIN ?= airplane_lift apple_lift cubesmall_lift cylindermedium_lift duck_lift mug_lift \
  phone_lift spheremedium_lift waterbottle_lift wineglass_lift
# (No dollar sign in it: it is expanded a second time in prerequisites.)
grasp_object = $(shell grep -m1 '^$(1)[[:space:]]' $(DATA)/objects.tsv | cut -f2)
grasp_chains = $(foreach f,$(FINGERS),--chain $(chain_$(f)))
grasp: $(foreach c,$(CLIPS),$(OUT)/grasp/$(c).report $(OUT)/grasp/$(c).zero.report \
  $(OUT)/grasp/$(c).rigid.report $(OUT)/grasp/$(c).network.report)
$(OUT)/grasp/rigs/%.rig: $(BIN)/rig-import
	@mkdir -p $(@D)
	$(BIN)/rig-import mjcf $(SCENES)/scene_$*.xml -o $@ --root lunate --object $* \
	  $(foreach f,$(FINGERS),--fingers $(tip_$(f)) --end-effector $(tip_$(f))) $(RIG_OPTIONS) --report $(OUT)/grasp/rigs/$*.report
# Static pattern rules: they take precedence over the fingers' $(OUT)/%.vec and %.report.
$(foreach c,$(sort $(CLIPS) $(GRASP_TRAIN)),$(OUT)/grasp/$(c).vec): $(OUT)/grasp/%.vec: $(DATA)/grasp/%.mot \
  $$(OUT)/grasp/rigs/$$(call grasp_object,$$*).rig $(BIN)/mocap-to-vectors
	$(BIN)/mocap-to-vectors $< --rig $(OUT)/grasp/rigs/$(call grasp_object,$*).rig $(grasp_chains) -o $@ 2> $@.warnings
$(foreach c,$(CLIPS),$(OUT)/grasp/$(c).report): $(OUT)/grasp/%.report: $(OUT)/grasp/%.vec $(BIN)/simulate
	$(BIN)/simulate $(OUT)/grasp/rigs/$(call grasp_object,$*).rig --track --motion $< $(BASE) \
	  --object-motion $(DATA)/object/$*.sto $(GRASP_OPTIONS) -o $(OUT)/grasp/$*.replay.vec \
	  --object-out $(OUT)/grasp/$*.object.sto --track-log $(OUT)/grasp/$*.track.sto --report $@
$(foreach c,$(CLIPS),$(OUT)/grasp/$(c).zero.report): $(OUT)/grasp/%.zero.report: $(OUT)/grasp/%.vec \
  $(BIN)/simulate
	$(BIN)/simulate $(OUT)/grasp/rigs/$(call grasp_object,$*).rig --activate FDS2=0 --motion $< $(BASE) \
	  --object-motion $(DATA)/object/$*.sto -o $(OUT)/grasp/$*.zero.vec --report $@
$(foreach c,$(CLIPS),$(OUT)/grasp/$(c).rigid.report): $(OUT)/grasp/%.rigid.report: $(OUT)/grasp/%.vec \
  $(BIN)/simulate
	$(BIN)/simulate $(OUT)/grasp/rigs/$(call grasp_object,$*).rig --hold-capture --motion $< $(BASE) \
	  --object-motion $(DATA)/object/$*.sto -o $(OUT)/grasp/$*.rigid.vec --report $@

$(OUT)/grasp/network.net: $(OUT)/grasp/rigs/$(call grasp_object,$(firstword $(GRASP_TRAIN))).rig \
  $(foreach c,$(GRASP_TRAIN),$(OUT)/grasp/$(c).vec) $(BIN)/train-controller
	$(BIN)/train-controller $< $(foreach c,$(GRASP_TRAIN),$(OUT)/grasp/$(c).vec) $(BASE) $(TRAIN_OPTIONS) \
	  --threads $(THREADS) --generations 1 -q -o $@.part 2> $@.warnings && mv $@.part $@
$(foreach c,$(CLIPS),$(OUT)/grasp/$(c).network.report): $(OUT)/grasp/%.network.report: $(OUT)/grasp/%.vec \
  $(OUT)/grasp/network.net $(BIN)/simulate
	$(BIN)/simulate $(OUT)/grasp/rigs/$(call grasp_object,$*).rig --network $(OUT)/grasp/network.net --motion $< $(BASE) \
	  --object-motion $(DATA)/object/$*.sto -o $(OUT)/grasp/$*.network.vec --report $@

# awk's median of a list of numbers (a string, each number after a space).
awk_median = function median(list,  a, m, i, j, x) { m = split(list, a, " "); for (i = 2; i <= m; i++) { x = a[i]; \
  for (j = i - 1; j >= 1 && a[j] + 0 > x + 0; j--) a[j + 1] = a[j]; a[j + 1] = x }; \
  return m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2 }

# One line per clip and replay: the object's error (RMS mm, share of frames within 2 cm, first
# frame 25 cm off, held, lifted, mm off just before the capture lifts it), the fingertips' (mm)
# and the effort; then per replay (the network's on its GRASP_TRAIN clips and on the others
# apart) the clips held, those never dropped, and the medians.
grasp-summary: grasp
	@printf 'clip\treplay\tobject_mm\twithin_2cm\tdropped\theld\tfingertip_mm\tmean_activation\tlifted\tbefore_lift_mm\n'
	@for c in $(CLIPS); do for kind in report zero.report rigid.report network.report; do \
	  trained=$$(case " $(GRASP_TRAIN) " in *" $$c "*) echo 1;; *) echo 0;; esac); \
	  awk -F'\t' -v clip=$$c -v kind=$$kind -v trained=$$trained '{ v[$$1] = $$2 } END { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", clip, \
	    kind == "report" ? "tracker" : kind == "zero.report" ? "zero" : kind == "rigid.report" ? "rigid" : \
	    trained ? "network_trained" : "network_unseen", v["object_position"], v["object_within_2cm"], v["object_dropped"], \
	    v["object_held"], v["fingertip"], v["mean_activation"], ("object_lifted" in v) ? v["object_lifted"] : "-", \
	    ("object_before_lift" in v) ? v["object_before_lift"] : "-" }' \
	    $(OUT)/grasp/$$c.$$kind; done; done > $(OUT)/grasp/summary.tsv
	@cat $(OUT)/grasp/summary.tsv
	@awk -F'\t' '{ n[$$2]++; held[$$2] += $$6; kept[$$2] += ($$5 == 0); lifts[$$2] += ($$9 != "-"); lifted[$$2] += ($$9 == 1); \
	    o[$$2] = o[$$2] " " $$3; t[$$2] = t[$$2] " " $$7; if ($$10 != "-") b[$$2] = b[$$2] " " $$10 } \
	    END { for (k in n) printf "%s: held %d of %d, never dropped %d, lifted %d of the %d the capture lifts, median object %s mm, median fingertip %s mm, median before the lift %s mm\n", \
	      k, held[k], n[k], kept[k], lifted[k], lifts[k], median(o[k]), median(t[k]), median(b[k]) } \
	    $(awk_median)' $(OUT)/grasp/summary.tsv

# The cross-check in MyoSuite's own MyoDM environment (tests/integration/grasp_in_myosuite.py),
# per clip that has one: the tracker on MyoHand's own muscles (--muscle-model native, the
# grasp's options as above; CLIP.native.sto its excitations) fed open-loop into it, the arm on
# the environment's reference; per clip a line for those excitations and one for zero beside
# them, then per replay the clips held and run to the end and the median object error.
# PYTHON: one with MyoSuite 2.12.2 (`pip install myosuite==2.12.2`, e.g. in a virtualenv).
PYTHON ?= python3
CROSS_CHECK := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../../tests/integration/grasp_in_myosuite.py)
# Asked of MyoSuite only when the goal is this one (a Python start, seconds with MyoSuite).
ifneq ($(filter grasp-myosuite,$(MAKECMDGOALS)),)
myosuite_clips := $(shell $(PYTHON) $(CROSS_CHECK) --clips $(CLIPS))
ifeq ($(myosuite_clips),)
$(error myohand: grasp-myosuite: no clip of CLIPS has a MyoSuite environment, or $(PYTHON) has no MyoSuite (pip install myosuite==2.12.2, then PYTHON=))
endif
endif
$(foreach c,$(CLIPS),$(OUT)/grasp/$(c).native.sto): $(OUT)/grasp/%.native.sto: $(OUT)/grasp/%.vec $(BIN)/simulate
	$(BIN)/simulate $(OUT)/grasp/rigs/$(call grasp_object,$*).rig --track --motion $< --base rig-rest --muscle-model native \
	  --object-motion $(DATA)/object/$*.sto $(GRASP_OPTIONS) -o $(OUT)/grasp/$*.native.vec --activations-out $@ \
	  --report $(OUT)/grasp/$*.native.report
$(OUT)/grasp/%.myosuite: $(OUT)/grasp/%.native.sto $(CROSS_CHECK)
	$(PYTHON) $(CROSS_CHECK) $* $< > $@.part && mv $@.part $@
grasp-myosuite: $(foreach c,$(myosuite_clips),$(OUT)/grasp/$(c).myosuite)
	@cat $^
	@cat $^ | awk '$$1 == "sinew:" || $$1 == "zero:" { k = $$1; n[k]++; held[k] += $$NF; \
	    split($$2, s, "/"); whole[k] += (s[1] == s[2]); o[k] = o[k] " " $$5 } \
	    END { for (k in n) printf "%s held %d of %d, ran to the end %d, median object %s mm RMS\n", \
	      k, held[k], n[k], whole[k], median(o[k]) } \
	    $(awk_median)'

summary: all
	@$(foreach f,$(FINGERS),\
	  printf '%s: trained on %s in %s s\n' $(f) "$(train_$(f))" "$$(cat $(OUT)/$(f)/training.seconds)"; \
	  for c in $(CLIPS); do \
	    for kind in report constant.report; do \
	      printf '%s\t%s\t%s\t%s\n' $(f) $$c $$kind "$$(awk -F'\t' 'NR>2 && NF==3 { printf "%s %s %s  ", $$1, $$2, $$3 }' $(OUT)/$(f)/$$c.$$kind)"; \
	    done; \
	  done;)
	@for c in $(CLIPS); do \
	  if [ -f $(OUT)/hand/$$c.report ]; then \
	    printf 'hand\t%s\treport\t%s\n' $$c "$$(awk -F'\t' 'NR>2 && NF==3 { printf "%s %s %s  ", $$1, $$2, $$3 }' $(OUT)/hand/$$c.report)"; \
	  fi; \
	done

# The batch as one page to open from the file system (scripts/batch-report): per finger (and
# the whole hand) the medians against the baseline and the training time, per clip its numbers,
# its tracking and activation plots, and its replay playing in 3D beside the capture's ghost.
# check-report loads it in headless Chromium and checks it against the reports (Chromium
# installed as `make check-viewer` installs it; screenshot in OUT/report-check.png).
REPORT ?= $(OUT)/report
SCRIPTS := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../../scripts)
empty :=
comma := ,
commas = $(subst $(empty) $(empty),$(comma),$(strip $(1)))
report_groups := $(FINGERS) $(if $(word 2,$(FINGERS)),hand)
report_options = --groups $(call commas,$(report_groups)) --clips $(call commas,$(CLIPS)) \
  $(foreach f,$(FINGERS),--trained $(f)=$(call commas,$(train_$(f))))
report: $(foreach g,$(report_groups),$(foreach c,$(CLIPS),$(OUT)/$(g)/$(c).report $(OUT)/$(g)/$(c).glb)) all
	python3 $(SCRIPTS)/batch-report $(OUT) -o $(REPORT) $(report_options)
check-report: report
	python3 $(SCRIPTS)/../tests/report/check_report.py $(REPORT) --batch $(OUT) $(report_options) \
	  --browser --screenshot $(OUT)/report-check.png

clean:
	rm -rf $(OUT)
