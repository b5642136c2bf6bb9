format: pipetool/scene-1
name: room_0077
cell: 0.1
room: [6.9, 5.0, 3.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.0]
- kind: column
  min: [0.0, 4.6, 0.0]
  max: [0.4, 5.0, 3.0]
- kind: column
  min: [6.5, 0.0, 0.0]
  max: [6.9, 0.4, 3.0]
- kind: column
  min: [6.5, 4.6, 0.0]
  max: [6.9, 5.0, 3.0]
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [6.9, 0.4, 3.0]
  role: main
- kind: beam
  min: [0.0, 4.6, 2.3]
  max: [6.9, 5.0, 3.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [0.4, 5.0, 3.0]
  role: main
- kind: beam
  min: [6.5, 0.0, 2.3]
  max: [6.9, 5.0, 3.0]
  role: main
- kind: beam
  min: [0.0, 3.5, 2.5]
  max: [6.9, 3.7, 3.0]
  role: secondary
pipes:
- id: p1
  start: [6.9, 3.15, 1.25]
  end: [0.0, 3.05, 1.55]
  diameter: 0.1
