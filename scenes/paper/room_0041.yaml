format: pipetool/scene-1
name: room_0041
cell: 0.1
room: [7.3, 8.4, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.3]
- kind: column
  min: [0.0, 7.9, 0.0]
  max: [0.5, 8.4, 3.3]
- kind: column
  min: [0.0, 4.3, 0.0]
  max: [0.5, 4.8, 3.3]
- kind: column
  min: [6.8, 0.0, 0.0]
  max: [7.3, 0.5, 3.3]
- kind: column
  min: [6.8, 7.9, 0.0]
  max: [7.3, 8.4, 3.3]
- kind: column
  min: [6.8, 4.3, 0.0]
  max: [7.3, 4.8, 3.3]
- kind: column
  min: [3.0, 0.0, 0.0]
  max: [3.5, 0.5, 3.3]
- kind: column
  min: [3.0, 7.9, 0.0]
  max: [3.5, 8.4, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [7.3, 0.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 8.1, 2.6]
  max: [7.3, 8.4, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [0.3, 8.4, 3.3]
  role: main
- kind: beam
  min: [7.0, 0.0, 2.6]
  max: [7.3, 8.4, 3.3]
  role: main
- kind: beam
  min: [3.1, 0.0, 2.6]
  max: [3.4, 8.4, 3.3]
  role: main
- kind: beam
  min: [0.0, 4.4, 2.6]
  max: [7.3, 4.7, 3.3]
  role: main
- kind: beam
  min: [2.1, 0.0, 2.8]
  max: [2.3, 8.4, 3.3]
  role: secondary
- kind: beam
  min: [4.2, 0.0, 2.8]
  max: [4.4, 8.4, 3.3]
  role: secondary
pipes:
- id: p1
  start: [0.0, 6.75, 2.25]
  end: [5.05, 0.0, 1.45]
  diameter: 0.1
