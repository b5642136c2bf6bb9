format: pipetool/scene-1
name: room_0025
cell: 0.1
room: [7.8, 8.1, 2.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 2.9]
- kind: column
  min: [0.0, 7.6, 0.0]
  max: [0.5, 8.1, 2.9]
- kind: column
  min: [0.0, 3.8, 0.0]
  max: [0.5, 4.3, 2.9]
- kind: column
  min: [7.3, 0.0, 0.0]
  max: [7.8, 0.5, 2.9]
- kind: column
  min: [7.3, 7.6, 0.0]
  max: [7.8, 8.1, 2.9]
- kind: column
  min: [7.3, 3.8, 0.0]
  max: [7.8, 4.3, 2.9]
- kind: column
  min: [4.2, 0.0, 0.0]
  max: [4.7, 0.5, 2.9]
- kind: column
  min: [4.2, 7.6, 0.0]
  max: [4.7, 8.1, 2.9]
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [7.8, 0.3, 2.9]
  role: main
- kind: beam
  min: [0.0, 7.8, 2.3]
  max: [7.8, 8.1, 2.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [0.3, 8.1, 2.9]
  role: main
- kind: beam
  min: [7.5, 0.0, 2.3]
  max: [7.8, 8.1, 2.9]
  role: main
- kind: beam
  min: [4.3, 0.0, 2.3]
  max: [4.6, 8.1, 2.9]
  role: main
- kind: beam
  min: [0.0, 3.9, 2.3]
  max: [7.8, 4.2, 2.9]
  role: main
- kind: beam
  min: [2.6, 0.0, 2.6]
  max: [2.8, 8.1, 2.9]
  role: secondary
- kind: beam
  min: [5.7, 0.0, 2.6]
  max: [5.9, 8.1, 2.9]
  role: secondary
pipes:
- id: p1
  start: [0.75, 8.1, 1.25]
  end: [1.95, 0.0, 2.25]
  diameter: 0.1
