format: pipetool/scene-1
name: room_0066
cell: 0.1
room: [9.6, 8.6, 3.7]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.7]
- kind: column
  min: [0.0, 8.2, 0.0]
  max: [0.4, 8.6, 3.7]
- kind: column
  min: [0.0, 4.3, 0.0]
  max: [0.4, 4.7, 3.7]
- kind: column
  min: [9.2, 0.0, 0.0]
  max: [9.6, 0.4, 3.7]
- kind: column
  min: [9.2, 8.2, 0.0]
  max: [9.6, 8.6, 3.7]
- kind: column
  min: [9.2, 4.3, 0.0]
  max: [9.6, 4.7, 3.7]
- kind: column
  min: [5.0, 0.0, 0.0]
  max: [5.4, 0.4, 3.7]
- kind: column
  min: [5.0, 8.2, 0.0]
  max: [5.4, 8.6, 3.7]
- kind: column
  min: [5.0, 4.3, 0.0]
  max: [5.4, 4.7, 3.7]
- kind: beam
  min: [0.0, 0.0, 3.1]
  max: [9.6, 0.4, 3.7]
  role: main
- kind: beam
  min: [0.0, 8.2, 3.1]
  max: [9.6, 8.6, 3.7]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.1]
  max: [0.4, 8.6, 3.7]
  role: main
- kind: beam
  min: [9.2, 0.0, 3.1]
  max: [9.6, 8.6, 3.7]
  role: main
- kind: beam
  min: [5.0, 0.0, 3.1]
  max: [5.4, 8.6, 3.7]
  role: main
- kind: beam
  min: [0.0, 4.3, 3.1]
  max: [9.6, 4.7, 3.7]
  role: main
- kind: beam
  min: [0.0, 2.6, 3.4]
  max: [9.6, 2.8, 3.7]
  role: secondary
- kind: beam
  min: [0.0, 5.4, 3.4]
  max: [9.6, 5.6, 3.7]
  role: secondary
pipes:
- id: p1
  start: [9.6, 2.15, 2.85]
  end: [0.0, 7.35, 2.85]
  diameter: 0.1
