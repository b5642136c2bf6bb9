format: pipetool/scene-1
name: room_0016
cell: 0.1
room: [9.3, 7.9, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.3]
- kind: column
  min: [0.0, 7.2, 0.0]
  max: [0.7, 7.9, 3.3]
- kind: column
  min: [0.0, 3.1, 0.0]
  max: [0.7, 3.8, 3.3]
- kind: column
  min: [8.6, 0.0, 0.0]
  max: [9.3, 0.7, 3.3]
- kind: column
  min: [8.6, 7.2, 0.0]
  max: [9.3, 7.9, 3.3]
- kind: column
  min: [8.6, 3.1, 0.0]
  max: [9.3, 3.8, 3.3]
- kind: column
  min: [4.8, 0.0, 0.0]
  max: [5.5, 0.7, 3.3]
- kind: column
  min: [4.8, 7.2, 0.0]
  max: [5.5, 7.9, 3.3]
- kind: column
  min: [4.8, 3.1, 0.0]
  max: [5.5, 3.8, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [9.3, 0.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 7.6, 2.6]
  max: [9.3, 7.9, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [0.3, 7.9, 3.3]
  role: main
- kind: beam
  min: [9.0, 0.0, 2.6]
  max: [9.3, 7.9, 3.3]
  role: main
- kind: beam
  min: [5.0, 0.0, 2.6]
  max: [5.3, 7.9, 3.3]
  role: main
- kind: beam
  min: [0.0, 3.3, 2.6]
  max: [9.3, 3.6, 3.3]
  role: main
- kind: beam
  min: [2.5, 0.0, 2.8]
  max: [2.7, 7.9, 3.3]
  role: secondary
- kind: beam
  min: [5.4, 0.0, 2.8]
  max: [5.6, 7.9, 3.3]
  role: secondary
- kind: beam
  min: [7.9, 0.0, 2.8]
  max: [8.1, 7.9, 3.3]
  role: secondary
pipes:
- id: p1
  start: [2.15, 7.9, 1.15]
  end: [4.25, 0.0, 0.85]
  diameter: 0.1
