format: pipetool/scene-1
name: room_0050
cell: 0.1
room: [6.9, 6.0, 3.2]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.2]
- kind: column
  min: [0.0, 5.4, 0.0]
  max: [0.6, 6.0, 3.2]
- kind: column
  min: [6.3, 0.0, 0.0]
  max: [6.9, 0.6, 3.2]
- kind: column
  min: [6.3, 5.4, 0.0]
  max: [6.9, 6.0, 3.2]
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [6.9, 0.4, 3.2]
  role: main
- kind: beam
  min: [0.0, 5.6, 2.5]
  max: [6.9, 6.0, 3.2]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [0.4, 6.0, 3.2]
  role: main
- kind: beam
  min: [6.5, 0.0, 2.5]
  max: [6.9, 6.0, 3.2]
  role: main
- kind: beam
  min: [3.4, 0.0, 2.9]
  max: [3.6, 6.0, 3.2]
  role: secondary
pipes:
- id: p1
  start: [0.0, 3.75, 1.75]
  end: [6.9, 4.95, 1.85]
  diameter: 0.1
