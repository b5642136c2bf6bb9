format: pipetool/scene-1
name: room_0074
cell: 0.1
room: [9.5, 6.4, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 2.8]
- kind: column
  min: [0.0, 5.9, 0.0]
  max: [0.5, 6.4, 2.8]
- kind: column
  min: [9.0, 0.0, 0.0]
  max: [9.5, 0.5, 2.8]
- kind: column
  min: [9.0, 5.9, 0.0]
  max: [9.5, 6.4, 2.8]
- kind: column
  min: [5.0, 0.0, 0.0]
  max: [5.5, 0.5, 2.8]
- kind: column
  min: [5.0, 5.9, 0.0]
  max: [5.5, 6.4, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.1]
  max: [9.5, 0.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 6.0, 2.1]
  max: [9.5, 6.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.1]
  max: [0.4, 6.4, 2.8]
  role: main
- kind: beam
  min: [9.1, 0.0, 2.1]
  max: [9.5, 6.4, 2.8]
  role: main
- kind: beam
  min: [5.0, 0.0, 2.1]
  max: [5.4, 6.4, 2.8]
  role: main
- kind: beam
  min: [3.4, 0.0, 2.3]
  max: [3.7, 6.4, 2.8]
  role: secondary
- kind: beam
  min: [6.3, 0.0, 2.3]
  max: [6.6, 6.4, 2.8]
  role: secondary
pipes:
- id: p1
  start: [4.65, 6.4, 0.45]
  end: [9.5, 0.55, 2.05]
  diameter: 0.1
