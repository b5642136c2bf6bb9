format: pipetool/scene-1
name: room_0018
cell: 0.1
room: [9.2, 6.5, 3.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.0]
- kind: column
  min: [0.0, 5.8, 0.0]
  max: [0.7, 6.5, 3.0]
- kind: column
  min: [8.5, 0.0, 0.0]
  max: [9.2, 0.7, 3.0]
- kind: column
  min: [8.5, 5.8, 0.0]
  max: [9.2, 6.5, 3.0]
- kind: column
  min: [4.2, 0.0, 0.0]
  max: [4.9, 0.7, 3.0]
- kind: column
  min: [4.2, 5.8, 0.0]
  max: [4.9, 6.5, 3.0]
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [9.2, 0.3, 3.0]
  role: main
- kind: beam
  min: [0.0, 6.2, 2.4]
  max: [9.2, 6.5, 3.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [0.3, 6.5, 3.0]
  role: main
- kind: beam
  min: [8.9, 0.0, 2.4]
  max: [9.2, 6.5, 3.0]
  role: main
- kind: beam
  min: [4.4, 0.0, 2.4]
  max: [4.7, 6.5, 3.0]
  role: main
- kind: beam
  min: [0.0, 2.4, 2.7]
  max: [9.2, 2.6, 3.0]
  role: secondary
- kind: beam
  min: [0.0, 5.4, 2.7]
  max: [9.2, 5.6, 3.0]
  role: secondary
pipes:
- id: p1
  start: [0.0, 4.05, 1.75]
  end: [6.65, 6.5, 0.85]
  diameter: 0.1
