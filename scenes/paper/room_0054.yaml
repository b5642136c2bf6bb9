format: pipetool/scene-1
name: room_0054
cell: 0.1
room: [5.5, 8.3, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.6]
- kind: column
  min: [0.0, 7.6, 0.0]
  max: [0.7, 8.3, 3.6]
- kind: column
  min: [0.0, 3.8, 0.0]
  max: [0.7, 4.5, 3.6]
- kind: column
  min: [4.8, 0.0, 0.0]
  max: [5.5, 0.7, 3.6]
- kind: column
  min: [4.8, 7.6, 0.0]
  max: [5.5, 8.3, 3.6]
- kind: column
  min: [4.8, 3.8, 0.0]
  max: [5.5, 4.5, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [5.5, 0.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 7.9, 2.8]
  max: [5.5, 8.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.4, 8.3, 3.6]
  role: main
- kind: beam
  min: [5.1, 0.0, 2.8]
  max: [5.5, 8.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 3.9, 2.8]
  max: [5.5, 4.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 2.5, 3.3]
  max: [5.5, 2.7, 3.6]
  role: secondary
- kind: beam
  min: [0.0, 4.9, 3.3]
  max: [5.5, 5.1, 3.6]
  role: secondary
- kind: beam
  min: [0.0, 7.0, 3.3]
  max: [5.5, 7.2, 3.6]
  role: secondary
pipes:
- id: p1
  start: [4.45, 8.3, 2.05]
  end: [5.5, 7.25, 2.45]
  diameter: 0.1
