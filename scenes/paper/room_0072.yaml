format: pipetool/scene-1
name: room_0072
cell: 0.1
room: [5.1, 9.9, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.3]
- kind: column
  min: [0.0, 9.3, 0.0]
  max: [0.6, 9.9, 3.3]
- kind: column
  min: [0.0, 4.8, 0.0]
  max: [0.6, 5.4, 3.3]
- kind: column
  min: [4.5, 0.0, 0.0]
  max: [5.1, 0.6, 3.3]
- kind: column
  min: [4.5, 9.3, 0.0]
  max: [5.1, 9.9, 3.3]
- kind: column
  min: [4.5, 4.8, 0.0]
  max: [5.1, 5.4, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [5.1, 0.4, 3.3]
  role: main
- kind: beam
  min: [0.0, 9.5, 2.6]
  max: [5.1, 9.9, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [0.4, 9.9, 3.3]
  role: main
- kind: beam
  min: [4.7, 0.0, 2.6]
  max: [5.1, 9.9, 3.3]
  role: main
- kind: beam
  min: [0.0, 4.9, 2.6]
  max: [5.1, 5.3, 3.3]
  role: main
- kind: beam
  min: [2.7, 0.0, 3.0]
  max: [3.0, 9.9, 3.3]
  role: secondary
pipes:
- id: p1
  start: [5.1, 4.35, 2.25]
  end: [0.0, 8.25, 1.25]
  diameter: 0.1
