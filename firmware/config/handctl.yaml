# Default configuration of handctl on the prosthesis computer.
# Every key is documented in README.md ("Configuration").
hand: barrett
can:
  interface: can0
tracker:
  port: /dev/ttyUSB0
  baud: 115200
  format: position-angles
  range_in: 36
input:
  device: /dev/input/by-id/usb-button-event-kbd
  close_key: KEY_C
  open_key: KEY_O
object:
  mesh: mug
  X_WorldObject: [1, 0, 0, 0.5,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
X_WorldTracker: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
rt:
  rate_hz: 500
  priority: 80
  cpu: 0
