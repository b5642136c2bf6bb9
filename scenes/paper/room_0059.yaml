format: pipetool/scene-1
name: room_0059
cell: 0.1
room: [9.5, 8.6, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 2.8]
- kind: column
  min: [0.0, 8.0, 0.0]
  max: [0.6, 8.6, 2.8]
- kind: column
  min: [0.0, 4.5, 0.0]
  max: [0.6, 5.1, 2.8]
- kind: column
  min: [8.9, 0.0, 0.0]
  max: [9.5, 0.6, 2.8]
- kind: column
  min: [8.9, 8.0, 0.0]
  max: [9.5, 8.6, 2.8]
- kind: column
  min: [8.9, 4.5, 0.0]
  max: [9.5, 5.1, 2.8]
- kind: column
  min: [4.8, 0.0, 0.0]
  max: [5.4, 0.6, 2.8]
- kind: column
  min: [4.8, 8.0, 0.0]
  max: [5.4, 8.6, 2.8]
- kind: column
  min: [4.8, 4.5, 0.0]
  max: [5.4, 5.1, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [9.5, 0.3, 2.8]
  role: main
- kind: beam
  min: [0.0, 8.3, 2.2]
  max: [9.5, 8.6, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [0.3, 8.6, 2.8]
  role: main
- kind: beam
  min: [9.2, 0.0, 2.2]
  max: [9.5, 8.6, 2.8]
  role: main
- kind: beam
  min: [5.0, 0.0, 2.2]
  max: [5.3, 8.6, 2.8]
  role: main
- kind: beam
  min: [0.0, 4.7, 2.2]
  max: [9.5, 5.0, 2.8]
  role: main
- kind: beam
  min: [0.0, 2.4, 2.5]
  max: [9.5, 2.6, 2.8]
  role: secondary
- kind: beam
  min: [0.0, 4.6, 2.5]
  max: [9.5, 4.8, 2.8]
  role: secondary
- kind: beam
  min: [0.0, 6.9, 2.5]
  max: [9.5, 7.1, 2.8]
  role: secondary
pipes:
- id: p1
  start: [0.0, 4.45, 0.45]
  end: [6.25, 0.0, 2.15]
  diameter: 0.1
