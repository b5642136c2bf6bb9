format: pipetool/scene-1
name: room_0093
cell: 0.1
room: [8.3, 8.2, 3.2]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.2]
- kind: column
  min: [0.0, 7.6, 0.0]
  max: [0.6, 8.2, 3.2]
- kind: column
  min: [0.0, 4.2, 0.0]
  max: [0.6, 4.8, 3.2]
- kind: column
  min: [7.7, 0.0, 0.0]
  max: [8.3, 0.6, 3.2]
- kind: column
  min: [7.7, 7.6, 0.0]
  max: [8.3, 8.2, 3.2]
- kind: column
  min: [7.7, 4.2, 0.0]
  max: [8.3, 4.8, 3.2]
- kind: column
  min: [3.7, 0.0, 0.0]
  max: [4.3, 0.6, 3.2]
- kind: column
  min: [3.7, 7.6, 0.0]
  max: [4.3, 8.2, 3.2]
- kind: column
  min: [3.7, 4.2, 0.0]
  max: [4.3, 4.8, 3.2]
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [8.3, 0.4, 3.2]
  role: main
- kind: beam
  min: [0.0, 7.8, 2.4]
  max: [8.3, 8.2, 3.2]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [0.4, 8.2, 3.2]
  role: main
- kind: beam
  min: [7.9, 0.0, 2.4]
  max: [8.3, 8.2, 3.2]
  role: main
- kind: beam
  min: [3.8, 0.0, 2.4]
  max: [4.2, 8.2, 3.2]
  role: main
- kind: beam
  min: [0.0, 4.3, 2.4]
  max: [8.3, 4.7, 3.2]
  role: main
- kind: beam
  min: [0.0, 2.6, 2.7]
  max: [8.3, 2.8, 3.2]
  role: secondary
- kind: beam
  min: [0.0, 5.6, 2.7]
  max: [8.3, 5.8, 3.2]
  role: secondary
pipes:
- id: p1
  start: [6.75, 0.0, 0.35]
  end: [8.3, 3.55, 1.85]
  diameter: 0.1
