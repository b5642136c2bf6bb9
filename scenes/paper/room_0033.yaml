format: pipetool/scene-1
name: room_0033
cell: 0.1
room: [6.7, 9.2, 3.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.0]
- kind: column
  min: [0.0, 8.8, 0.0]
  max: [0.4, 9.2, 3.0]
- kind: column
  min: [0.0, 4.8, 0.0]
  max: [0.4, 5.2, 3.0]
- kind: column
  min: [6.3, 0.0, 0.0]
  max: [6.7, 0.4, 3.0]
- kind: column
  min: [6.3, 8.8, 0.0]
  max: [6.7, 9.2, 3.0]
- kind: column
  min: [6.3, 4.8, 0.0]
  max: [6.7, 5.2, 3.0]
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [6.7, 0.3, 3.0]
  role: main
- kind: beam
  min: [0.0, 8.9, 2.2]
  max: [6.7, 9.2, 3.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [0.3, 9.2, 3.0]
  role: main
- kind: beam
  min: [6.4, 0.0, 2.2]
  max: [6.7, 9.2, 3.0]
  role: main
- kind: beam
  min: [0.0, 4.9, 2.2]
  max: [6.7, 5.2, 3.0]
  role: main
- kind: beam
  min: [0.0, 2.2, 2.4]
  max: [6.7, 2.4, 3.0]
  role: secondary
- kind: beam
  min: [0.0, 5.2, 2.4]
  max: [6.7, 5.4, 3.0]
  role: secondary
pipes:
- id: p1
  start: [0.0, 5.25, 1.15]
  end: [2.35, 0.0, 1.35]
  diameter: 0.1
