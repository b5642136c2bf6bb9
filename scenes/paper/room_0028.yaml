format: pipetool/scene-1
name: room_0028
cell: 0.1
room: [8.5, 9.0, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.4]
- kind: column
  min: [0.0, 8.3, 0.0]
  max: [0.7, 9.0, 3.4]
- kind: column
  min: [0.0, 4.7, 0.0]
  max: [0.7, 5.4, 3.4]
- kind: column
  min: [7.8, 0.0, 0.0]
  max: [8.5, 0.7, 3.4]
- kind: column
  min: [7.8, 8.3, 0.0]
  max: [8.5, 9.0, 3.4]
- kind: column
  min: [7.8, 4.7, 0.0]
  max: [8.5, 5.4, 3.4]
- kind: column
  min: [4.3, 0.0, 0.0]
  max: [5.0, 0.7, 3.4]
- kind: column
  min: [4.3, 8.3, 0.0]
  max: [5.0, 9.0, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [8.5, 0.3, 3.4]
  role: main
- kind: beam
  min: [0.0, 8.7, 2.7]
  max: [8.5, 9.0, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.3, 9.0, 3.4]
  role: main
- kind: beam
  min: [8.2, 0.0, 2.7]
  max: [8.5, 9.0, 3.4]
  role: main
- kind: beam
  min: [4.5, 0.0, 2.7]
  max: [4.8, 9.0, 3.4]
  role: main
- kind: beam
  min: [0.0, 4.9, 2.7]
  max: [8.5, 5.2, 3.4]
  role: main
- kind: beam
  min: [0.0, 3.5, 2.9]
  max: [8.5, 3.7, 3.4]
  role: secondary
- kind: beam
  min: [0.0, 5.8, 2.9]
  max: [8.5, 6.0, 3.4]
  role: secondary
pipes:
- id: p1
  start: [6.35, 0.0, 1.45]
  end: [8.5, 6.35, 1.65]
  diameter: 0.1
