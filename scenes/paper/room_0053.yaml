format: pipetool/scene-1
name: room_0053
cell: 0.1
room: [8.2, 6.3, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.4]
- kind: column
  min: [0.0, 5.9, 0.0]
  max: [0.4, 6.3, 3.4]
- kind: column
  min: [7.8, 0.0, 0.0]
  max: [8.2, 0.4, 3.4]
- kind: column
  min: [7.8, 5.9, 0.0]
  max: [8.2, 6.3, 3.4]
- kind: column
  min: [3.9, 0.0, 0.0]
  max: [4.3, 0.4, 3.4]
- kind: column
  min: [3.9, 5.9, 0.0]
  max: [4.3, 6.3, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [8.2, 0.3, 3.4]
  role: main
- kind: beam
  min: [0.0, 6.0, 2.8]
  max: [8.2, 6.3, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.3, 6.3, 3.4]
  role: main
- kind: beam
  min: [7.9, 0.0, 2.8]
  max: [8.2, 6.3, 3.4]
  role: main
- kind: beam
  min: [4.0, 0.0, 2.8]
  max: [4.3, 6.3, 3.4]
  role: main
- kind: beam
  min: [3.5, 0.0, 3.0]
  max: [3.7, 6.3, 3.4]
  role: secondary
- kind: beam
  min: [6.4, 0.0, 3.0]
  max: [6.6, 6.3, 3.4]
  role: secondary
pipes:
- id: p1
  start: [7.05, 6.3, 1.35]
  end: [3.45, 0.0, 1.75]
  diameter: 0.1
