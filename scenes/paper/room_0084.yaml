format: pipetool/scene-1
name: room_0084
cell: 0.1
room: [6.8, 6.7, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.6]
- kind: column
  min: [0.0, 6.1, 0.0]
  max: [0.6, 6.7, 3.6]
- kind: column
  min: [6.2, 0.0, 0.0]
  max: [6.8, 0.6, 3.6]
- kind: column
  min: [6.2, 6.1, 0.0]
  max: [6.8, 6.7, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [6.8, 0.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 6.3, 2.8]
  max: [6.8, 6.7, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.4, 6.7, 3.6]
  role: main
- kind: beam
  min: [6.4, 0.0, 2.8]
  max: [6.8, 6.7, 3.6]
  role: main
- kind: beam
  min: [2.7, 0.0, 3.2]
  max: [3.0, 6.7, 3.6]
  role: secondary
pipes:
- id: p1
  start: [0.0, 1.15, 1.55]
  end: [1.85, 0.0, 1.15]
  diameter: 0.1
