format: pipetool/scene-1
name: room_0092
cell: 0.1
room: [6.6, 6.2, 3.1]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.1]
- kind: column
  min: [0.0, 5.6, 0.0]
  max: [0.6, 6.2, 3.1]
- kind: column
  min: [6.0, 0.0, 0.0]
  max: [6.6, 0.6, 3.1]
- kind: column
  min: [6.0, 5.6, 0.0]
  max: [6.6, 6.2, 3.1]
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [6.6, 0.3, 3.1]
  role: main
- kind: beam
  min: [0.0, 5.9, 2.3]
  max: [6.6, 6.2, 3.1]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [0.3, 6.2, 3.1]
  role: main
- kind: beam
  min: [6.3, 0.0, 2.3]
  max: [6.6, 6.2, 3.1]
  role: main
- kind: beam
  min: [3.0, 0.0, 2.5]
  max: [3.2, 6.2, 3.1]
  role: secondary
pipes:
- id: p1
  start: [0.0, 4.95, 0.55]
  end: [6.6, 0.75, 0.35]
  diameter: 0.1
