format: pipetool/scene-1
name: room_0079
cell: 0.1
room: [7.1, 7.0, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.6]
- kind: column
  min: [0.0, 6.3, 0.0]
  max: [0.7, 7.0, 3.6]
- kind: column
  min: [6.4, 0.0, 0.0]
  max: [7.1, 0.7, 3.6]
- kind: column
  min: [6.4, 6.3, 0.0]
  max: [7.1, 7.0, 3.6]
- kind: column
  min: [3.3, 0.0, 0.0]
  max: [4.0, 0.7, 3.6]
- kind: column
  min: [3.3, 6.3, 0.0]
  max: [4.0, 7.0, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [7.1, 0.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 6.6, 2.8]
  max: [7.1, 7.0, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.4, 7.0, 3.6]
  role: main
- kind: beam
  min: [6.7, 0.0, 2.8]
  max: [7.1, 7.0, 3.6]
  role: main
- kind: beam
  min: [3.4, 0.0, 2.8]
  max: [3.8, 7.0, 3.6]
  role: main
- kind: beam
  min: [2.5, 0.0, 3.3]
  max: [2.8, 7.0, 3.6]
  role: secondary
- kind: beam
  min: [5.6, 0.0, 3.3]
  max: [5.9, 7.0, 3.6]
  role: secondary
pipes:
- id: p1
  start: [7.1, 2.85, 1.25]
  end: [4.05, 0.0, 2.55]
  diameter: 0.1
