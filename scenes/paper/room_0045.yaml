format: pipetool/scene-1
name: room_0045
cell: 0.1
room: [8.7, 6.5, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 2.8]
- kind: column
  min: [0.0, 5.9, 0.0]
  max: [0.6, 6.5, 2.8]
- kind: column
  min: [8.1, 0.0, 0.0]
  max: [8.7, 0.6, 2.8]
- kind: column
  min: [8.1, 5.9, 0.0]
  max: [8.7, 6.5, 2.8]
- kind: column
  min: [3.7, 0.0, 0.0]
  max: [4.3, 0.6, 2.8]
- kind: column
  min: [3.7, 5.9, 0.0]
  max: [4.3, 6.5, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [8.7, 0.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 6.1, 2.2]
  max: [8.7, 6.5, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [0.4, 6.5, 2.8]
  role: main
- kind: beam
  min: [8.3, 0.0, 2.2]
  max: [8.7, 6.5, 2.8]
  role: main
- kind: beam
  min: [3.8, 0.0, 2.2]
  max: [4.2, 6.5, 2.8]
  role: main
- kind: beam
  min: [3.5, 0.0, 2.5]
  max: [3.7, 6.5, 2.8]
  role: secondary
- kind: beam
  min: [6.5, 0.0, 2.5]
  max: [6.7, 6.5, 2.8]
  role: secondary
pipes:
- id: p1
  start: [2.95, 0.0, 0.45]
  end: [8.7, 3.45, 0.35]
  diameter: 0.1
