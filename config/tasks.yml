# The task catalog: the one place that says which tasks exist, which
# pictogram selects each, which object classes it acts on and what the user
# hears. Adding a task is adding an entry here (and training the pictogram
# detector with its new class: `scripts/train-models`).
#
# - The pictogram detector's class names are the task names, in this order
#   (class id = position in `tasks`).
# - `objects`: class names of the object detector the task accepts.
# - `secondary`: a second object the user looks at next (fill cup: the cup
#   to pour into); `timeout_s` bounds the wait.
# - `action: cancel`: the stop pictogram, the one thing that acts while the
#   robot is busy.
# - `object_sizes`: how big each object detector class can look to the
#   robot (largest side of what its camera sees, metres): the localizer
#   refuses a target outside (a box that took in the table, a speck).
#   `max_height_m`: how high a flat thing's surface can rise over the table
#   (a plate, cutlery): a taller one in its box stands in front of it.
#   `round_top`: the top face is a disc; where the centre is taken from
#   its middle, it must be seen whole (about as deep as wide).
# - `pictogram.icons`: SVG icons from assets/icons (licence recorded there),
#   drawn inside the common frame; `frame`: black (task) or stop (red octagon);
#   `layout` for two icons: pour (fill cup) or give (hand over).
version: 1
tasks:
  - name: drink
    pictogram: { icons: [mdi/coffee] }
    objects: [cup]
    cue: drink
  - name: fill-cup
    pictogram: { icons: [mdi/bottle-soda, mdi/cup-outline], layout: pour }
    objects: [bottle]
    secondary: { objects: [cup], timeout_s: 5.0, cue: look at the cup to fill }
    cue: fill cup
  - name: eat
    pictogram: { icons: [mdi/silverware-fork-knife] }
    objects: [fork, spoon, plate]
    cue: eat
  - name: scratch
    pictogram: { icons: [mdi/hand-back-left] }
    objects: [brush]
    cue: scratch
  - name: switch-light
    pictogram: { icons: [mdi/lightbulb-on] }
    objects: [lamp]
    cue: switch the light
  - name: brush
    pictogram: { icons: [mdi/toothbrush] }
    objects: [brush]
    cue: brush
  - name: pick
    pictogram: { icons: [mdi/hand-extended] }
    objects: [bottle, cup, fork, spoon, plate, box, book, brush]
    cue: pick
  - name: place
    pictogram: { icons: [mdi/package-down] }
    objects: [bottle, cup, fork, spoon, plate, box, book, brush]
    cue: place
  - name: stop
    pictogram: { icons: [mdi/hand-back-right], frame: stop }
    objects: []
    action: cancel
    cue: stop
  # Added after the paper's set, the way any task is added (docs/adding-a-task.md):
  # an entry at the end (existing class ids stay), an icon, the objects it
  # accepts; its robot side is the example operator operators/hand-over.
  - name: hand-over
    pictogram: { icons: [mdi/package-up, mdi/hand-extended], layout: give }
    objects: [book, box, bottle, cup]
    cue: hand over

# Physical sizes of real objects, not of the simulator's: a partial view
# can be half an object's size, a leak into the background is larger.
object_sizes:
  cup: { min_m: 0.03, max_m: 0.25, max_height_m: 0.20, round_top: true }
  bottle: { min_m: 0.05, max_m: 0.45, round_top: true }
  fork: { min_m: 0.04, max_m: 0.30, max_height_m: 0.04 }
  spoon: { min_m: 0.04, max_m: 0.30, max_height_m: 0.04 }
  plate: { min_m: 0.06, max_m: 0.40, max_height_m: 0.06, round_top: true }
  brush: { min_m: 0.04, max_m: 0.40 }
  lamp: { min_m: 0.08, max_m: 0.90, round_top: true }
  box: { min_m: 0.02, max_m: 0.60 }
  book: { min_m: 0.05, max_m: 0.50 }
  apple: { min_m: 0.03, max_m: 0.15, round_top: true }
