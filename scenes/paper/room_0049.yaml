format: pipetool/scene-1
name: room_0049
cell: 0.1
room: [5.1, 7.7, 3.1]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.1]
- kind: column
  min: [0.0, 7.1, 0.0]
  max: [0.6, 7.7, 3.1]
- kind: column
  min: [0.0, 3.7, 0.0]
  max: [0.6, 4.3, 3.1]
- kind: column
  min: [4.5, 0.0, 0.0]
  max: [5.1, 0.6, 3.1]
- kind: column
  min: [4.5, 7.1, 0.0]
  max: [5.1, 7.7, 3.1]
- kind: column
  min: [4.5, 3.7, 0.0]
  max: [5.1, 4.3, 3.1]
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [5.1, 0.3, 3.1]
  role: main
- kind: beam
  min: [0.0, 7.4, 2.5]
  max: [5.1, 7.7, 3.1]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [0.3, 7.7, 3.1]
  role: main
- kind: beam
  min: [4.8, 0.0, 2.5]
  max: [5.1, 7.7, 3.1]
  role: main
- kind: beam
  min: [0.0, 3.9, 2.5]
  max: [5.1, 4.2, 3.1]
  role: main
- kind: beam
  min: [0.0, 3.4, 2.7]
  max: [5.1, 3.6, 3.1]
  role: secondary
- kind: beam
  min: [0.0, 5.7, 2.7]
  max: [5.1, 5.9, 3.1]
  role: secondary
pipes:
- id: p1
  start: [5.1, 2.45, 1.45]
  end: [3.65, 7.7, 1.95]
  diameter: 0.1
