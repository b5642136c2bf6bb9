format: pipetool/scene-1
name: room_0048
cell: 0.1
room: [7.1, 8.4, 3.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.9]
- kind: column
  min: [0.0, 7.7, 0.0]
  max: [0.7, 8.4, 3.9]
- kind: column
  min: [0.0, 4.4, 0.0]
  max: [0.7, 5.1, 3.9]
- kind: column
  min: [6.4, 0.0, 0.0]
  max: [7.1, 0.7, 3.9]
- kind: column
  min: [6.4, 7.7, 0.0]
  max: [7.1, 8.4, 3.9]
- kind: column
  min: [6.4, 4.4, 0.0]
  max: [7.1, 5.1, 3.9]
- kind: column
  min: [3.2, 0.0, 0.0]
  max: [3.9, 0.7, 3.9]
- kind: column
  min: [3.2, 7.7, 0.0]
  max: [3.9, 8.4, 3.9]
- kind: column
  min: [3.2, 4.4, 0.0]
  max: [3.9, 5.1, 3.9]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [7.1, 0.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 8.0, 3.2]
  max: [7.1, 8.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.4, 8.4, 3.9]
  role: main
- kind: beam
  min: [6.7, 0.0, 3.2]
  max: [7.1, 8.4, 3.9]
  role: main
- kind: beam
  min: [3.3, 0.0, 3.2]
  max: [3.7, 8.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 4.5, 3.2]
  max: [7.1, 4.9, 3.9]
  role: main
- kind: beam
  min: [0.0, 3.4, 3.4]
  max: [7.1, 3.7, 3.9]
  role: secondary
- kind: beam
  min: [0.0, 6.8, 3.4]
  max: [7.1, 7.1, 3.9]
  role: secondary
pipes:
- id: p1
  start: [5.75, 8.4, 2.45]
  end: [7.1, 2.15, 1.05]
  diameter: 0.1
