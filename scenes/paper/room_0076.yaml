format: pipetool/scene-1
name: room_0076
cell: 0.1
room: [9.2, 5.2, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.4]
- kind: column
  min: [0.0, 4.8, 0.0]
  max: [0.4, 5.2, 3.4]
- kind: column
  min: [8.8, 0.0, 0.0]
  max: [9.2, 0.4, 3.4]
- kind: column
  min: [8.8, 4.8, 0.0]
  max: [9.2, 5.2, 3.4]
- kind: column
  min: [3.9, 0.0, 0.0]
  max: [4.3, 0.4, 3.4]
- kind: column
  min: [3.9, 4.8, 0.0]
  max: [4.3, 5.2, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [9.2, 0.3, 3.4]
  role: main
- kind: beam
  min: [0.0, 4.9, 2.7]
  max: [9.2, 5.2, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.3, 5.2, 3.4]
  role: main
- kind: beam
  min: [8.9, 0.0, 2.7]
  max: [9.2, 5.2, 3.4]
  role: main
- kind: beam
  min: [4.0, 0.0, 2.7]
  max: [4.3, 5.2, 3.4]
  role: main
- kind: beam
  min: [2.1, 0.0, 3.0]
  max: [2.3, 5.2, 3.4]
  role: secondary
- kind: beam
  min: [4.8, 0.0, 3.0]
  max: [5.0, 5.2, 3.4]
  role: secondary
- kind: beam
  min: [8.1, 0.0, 3.0]
  max: [8.3, 5.2, 3.4]
  role: secondary
pipes:
- id: p1
  start: [9.2, 0.45, 0.55]
  end: [0.0, 1.65, 1.75]
  diameter: 0.1
