format: pipetool/scene-1
name: room_0027
cell: 0.1
room: [7.3, 8.0, 3.5]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.5]
- kind: column
  min: [0.0, 7.6, 0.0]
  max: [0.4, 8.0, 3.5]
- kind: column
  min: [0.0, 3.4, 0.0]
  max: [0.4, 3.8, 3.5]
- kind: column
  min: [6.9, 0.0, 0.0]
  max: [7.3, 0.4, 3.5]
- kind: column
  min: [6.9, 7.6, 0.0]
  max: [7.3, 8.0, 3.5]
- kind: column
  min: [6.9, 3.4, 0.0]
  max: [7.3, 3.8, 3.5]
- kind: column
  min: [3.4, 0.0, 0.0]
  max: [3.8, 0.4, 3.5]
- kind: column
  min: [3.4, 7.6, 0.0]
  max: [3.8, 8.0, 3.5]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [7.3, 0.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 7.6, 2.8]
  max: [7.3, 8.0, 3.5]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.4, 8.0, 3.5]
  role: main
- kind: beam
  min: [6.9, 0.0, 2.8]
  max: [7.3, 8.0, 3.5]
  role: main
- kind: beam
  min: [3.4, 0.0, 2.8]
  max: [3.8, 8.0, 3.5]
  role: main
- kind: beam
  min: [0.0, 3.4, 2.8]
  max: [7.3, 3.8, 3.5]
  role: main
- kind: beam
  min: [2.3, 0.0, 3.2]
  max: [2.6, 8.0, 3.5]
  role: secondary
- kind: beam
  min: [5.0, 0.0, 3.2]
  max: [5.3, 8.0, 3.5]
  role: secondary
pipes:
- id: p1
  start: [7.3, 6.45, 0.85]
  end: [0.0, 5.05, 0.45]
  diameter: 0.1
