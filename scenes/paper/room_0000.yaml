format: pipetool/scene-1
name: room_0000
cell: 0.1
room: [6.2, 8.4, 2.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 2.9]
- kind: column
  min: [0.0, 8.0, 0.0]
  max: [0.4, 8.4, 2.9]
- kind: column
  min: [0.0, 4.3, 0.0]
  max: [0.4, 4.7, 2.9]
- kind: column
  min: [5.8, 0.0, 0.0]
  max: [6.2, 0.4, 2.9]
- kind: column
  min: [5.8, 8.0, 0.0]
  max: [6.2, 8.4, 2.9]
- kind: column
  min: [5.8, 4.3, 0.0]
  max: [6.2, 4.7, 2.9]
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [6.2, 0.3, 2.9]
  role: main
- kind: beam
  min: [0.0, 8.1, 2.3]
  max: [6.2, 8.4, 2.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.3]
  max: [0.3, 8.4, 2.9]
  role: main
- kind: beam
  min: [5.9, 0.0, 2.3]
  max: [6.2, 8.4, 2.9]
  role: main
- kind: beam
  min: [0.0, 4.4, 2.3]
  max: [6.2, 4.7, 2.9]
  role: main
- kind: beam
  min: [0.0, 3.5, 2.5]
  max: [6.2, 3.7, 2.9]
  role: secondary
- kind: beam
  min: [0.0, 5.6, 2.5]
  max: [6.2, 5.8, 2.9]
  role: secondary
pipes:
- id: p1
  start: [3.15, 0.0, 1.65]
  end: [2.15, 8.4, 1.05]
  diameter: 0.1
