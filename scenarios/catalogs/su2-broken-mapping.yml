# SU2's deliberately broken class mapping: the shipped catalog, except that
# Place accepts only a class the object detector does not know, so no robot
# box passes the class gate and the matcher must fall back to in-the-wild.
extends: ../../config/tasks.yml
objects:
  place: [not-a-detector-class]
