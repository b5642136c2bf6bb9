format: pipetool/scene-1
name: room_0002
cell: 0.1
room: [7.1, 7.1, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.3]
- kind: column
  min: [0.0, 6.5, 0.0]
  max: [0.6, 7.1, 3.3]
- kind: column
  min: [0.0, 2.7, 0.0]
  max: [0.6, 3.3, 3.3]
- kind: column
  min: [6.5, 0.0, 0.0]
  max: [7.1, 0.6, 3.3]
- kind: column
  min: [6.5, 6.5, 0.0]
  max: [7.1, 7.1, 3.3]
- kind: column
  min: [6.5, 2.7, 0.0]
  max: [7.1, 3.3, 3.3]
- kind: column
  min: [2.9, 0.0, 0.0]
  max: [3.5, 0.6, 3.3]
- kind: column
  min: [2.9, 6.5, 0.0]
  max: [3.5, 7.1, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [7.1, 0.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 6.8, 2.7]
  max: [7.1, 7.1, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.3, 7.1, 3.3]
  role: main
- kind: beam
  min: [6.8, 0.0, 2.7]
  max: [7.1, 7.1, 3.3]
  role: main
- kind: beam
  min: [3.1, 0.0, 2.7]
  max: [3.4, 7.1, 3.3]
  role: main
- kind: beam
  min: [0.0, 2.9, 2.7]
  max: [7.1, 3.2, 3.3]
  role: main
- kind: beam
  min: [2.7, 0.0, 2.9]
  max: [2.9, 7.1, 3.3]
  role: secondary
- kind: beam
  min: [5.4, 0.0, 2.9]
  max: [5.6, 7.1, 3.3]
  role: secondary
pipes:
- id: p1
  start: [0.85, 0.0, 1.25]
  end: [7.1, 4.85, 2.15]
  diameter: 0.1
