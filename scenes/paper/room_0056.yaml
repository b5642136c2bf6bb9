format: pipetool/scene-1
name: room_0056
cell: 0.1
room: [8.6, 6.7, 3.5]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.5]
- kind: column
  min: [0.0, 6.1, 0.0]
  max: [0.6, 6.7, 3.5]
- kind: column
  min: [8.0, 0.0, 0.0]
  max: [8.6, 0.6, 3.5]
- kind: column
  min: [8.0, 6.1, 0.0]
  max: [8.6, 6.7, 3.5]
- kind: column
  min: [3.6, 0.0, 0.0]
  max: [4.2, 0.6, 3.5]
- kind: column
  min: [3.6, 6.1, 0.0]
  max: [4.2, 6.7, 3.5]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [8.6, 0.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 6.3, 2.7]
  max: [8.6, 6.7, 3.5]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.4, 6.7, 3.5]
  role: main
- kind: beam
  min: [8.2, 0.0, 2.7]
  max: [8.6, 6.7, 3.5]
  role: main
- kind: beam
  min: [3.7, 0.0, 2.7]
  max: [4.1, 6.7, 3.5]
  role: main
- kind: beam
  min: [3.3, 0.0, 3.1]
  max: [3.5, 6.7, 3.5]
  role: secondary
- kind: beam
  min: [6.1, 0.0, 3.1]
  max: [6.3, 6.7, 3.5]
  role: secondary
pipes:
- id: p1
  start: [0.0, 5.25, 1.45]
  end: [0.95, 0.0, 1.35]
  diameter: 0.1
