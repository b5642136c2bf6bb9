format: pipetool/scene-1
name: room_0051
cell: 0.1
room: [8.3, 6.1, 3.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.0]
- kind: column
  min: [0.0, 5.5, 0.0]
  max: [0.6, 6.1, 3.0]
- kind: column
  min: [7.7, 0.0, 0.0]
  max: [8.3, 0.6, 3.0]
- kind: column
  min: [7.7, 5.5, 0.0]
  max: [8.3, 6.1, 3.0]
- kind: column
  min: [3.3, 0.0, 0.0]
  max: [3.9, 0.6, 3.0]
- kind: column
  min: [3.3, 5.5, 0.0]
  max: [3.9, 6.1, 3.0]
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [8.3, 0.4, 3.0]
  role: main
- kind: beam
  min: [0.0, 5.7, 2.2]
  max: [8.3, 6.1, 3.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [0.4, 6.1, 3.0]
  role: main
- kind: beam
  min: [7.9, 0.0, 2.2]
  max: [8.3, 6.1, 3.0]
  role: main
- kind: beam
  min: [3.4, 0.0, 2.2]
  max: [3.8, 6.1, 3.0]
  role: main
- kind: beam
  min: [0.0, 2.8, 2.6]
  max: [8.3, 3.0, 3.0]
  role: secondary
pipes:
- id: p1
  start: [4.05, 0.0, 1.55]
  end: [0.0, 4.65, 1.25]
  diameter: 0.1
