format: pipetool/scene-1
name: room_0098
cell: 0.1
room: [9.1, 7.8, 3.1]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.1]
- kind: column
  min: [0.0, 7.3, 0.0]
  max: [0.5, 7.8, 3.1]
- kind: column
  min: [0.0, 3.2, 0.0]
  max: [0.5, 3.7, 3.1]
- kind: column
  min: [8.6, 0.0, 0.0]
  max: [9.1, 0.5, 3.1]
- kind: column
  min: [8.6, 7.3, 0.0]
  max: [9.1, 7.8, 3.1]
- kind: column
  min: [8.6, 3.2, 0.0]
  max: [9.1, 3.7, 3.1]
- kind: column
  min: [4.1, 0.0, 0.0]
  max: [4.6, 0.5, 3.1]
- kind: column
  min: [4.1, 7.3, 0.0]
  max: [4.6, 7.8, 3.1]
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [9.1, 0.3, 3.1]
  role: main
- kind: beam
  min: [0.0, 7.5, 2.3]
  max: [9.1, 7.8, 3.1]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [0.3, 7.8, 3.1]
  role: main
- kind: beam
  min: [8.8, 0.0, 2.3]
  max: [9.1, 7.8, 3.1]
  role: main
- kind: beam
  min: [4.2, 0.0, 2.3]
  max: [4.5, 7.8, 3.1]
  role: main
- kind: beam
  min: [0.0, 3.3, 2.3]
  max: [9.1, 3.6, 3.1]
  role: main
- kind: beam
  min: [0.0, 2.6, 2.7]
  max: [9.1, 2.8, 3.1]
  role: secondary
- kind: beam
  min: [0.0, 5.6, 2.7]
  max: [9.1, 5.8, 3.1]
  role: secondary
pipes:
- id: p1
  start: [0.0, 5.65, 0.95]
  end: [9.1, 3.05, 1.05]
  diameter: 0.1
