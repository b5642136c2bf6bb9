format: pipetool/scene-1
name: room_0021
cell: 0.1
room: [9.8, 7.2, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.4]
- kind: column
  min: [0.0, 6.8, 0.0]
  max: [0.4, 7.2, 3.4]
- kind: column
  min: [0.0, 3.6, 0.0]
  max: [0.4, 4.0, 3.4]
- kind: column
  min: [9.4, 0.0, 0.0]
  max: [9.8, 0.4, 3.4]
- kind: column
  min: [9.4, 6.8, 0.0]
  max: [9.8, 7.2, 3.4]
- kind: column
  min: [9.4, 3.6, 0.0]
  max: [9.8, 4.0, 3.4]
- kind: column
  min: [5.0, 0.0, 0.0]
  max: [5.4, 0.4, 3.4]
- kind: column
  min: [5.0, 6.8, 0.0]
  max: [5.4, 7.2, 3.4]
- kind: column
  min: [5.0, 3.6, 0.0]
  max: [5.4, 4.0, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [9.8, 0.3, 3.4]
  role: main
- kind: beam
  min: [0.0, 6.9, 2.8]
  max: [9.8, 7.2, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.3, 7.2, 3.4]
  role: main
- kind: beam
  min: [9.5, 0.0, 2.8]
  max: [9.8, 7.2, 3.4]
  role: main
- kind: beam
  min: [5.1, 0.0, 2.8]
  max: [5.4, 7.2, 3.4]
  role: main
- kind: beam
  min: [0.0, 3.7, 2.8]
  max: [9.8, 4.0, 3.4]
  role: main
- kind: beam
  min: [3.2, 0.0, 3.0]
  max: [3.4, 7.2, 3.4]
  role: secondary
- kind: beam
  min: [5.8, 0.0, 3.0]
  max: [6.0, 7.2, 3.4]
  role: secondary
- kind: beam
  min: [8.3, 0.0, 3.0]
  max: [8.5, 7.2, 3.4]
  role: secondary
pipes:
- id: p1
  start: [9.8, 2.95, 2.75]
  end: [3.55, 7.2, 2.55]
  diameter: 0.1
