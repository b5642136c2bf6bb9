format: pipetool/scene-1
name: room_0055
cell: 0.1
room: [6.4, 9.1, 4.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 4.0]
- kind: column
  min: [0.0, 8.5, 0.0]
  max: [0.6, 9.1, 4.0]
- kind: column
  min: [0.0, 4.6, 0.0]
  max: [0.6, 5.2, 4.0]
- kind: column
  min: [5.8, 0.0, 0.0]
  max: [6.4, 0.6, 4.0]
- kind: column
  min: [5.8, 8.5, 0.0]
  max: [6.4, 9.1, 4.0]
- kind: column
  min: [5.8, 4.6, 0.0]
  max: [6.4, 5.2, 4.0]
- kind: beam
  min: [0.0, 0.0, 3.4]
  max: [6.4, 0.3, 4.0]
  role: main
- kind: beam
  min: [0.0, 8.8, 3.4]
  max: [6.4, 9.1, 4.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.4]
  max: [0.3, 9.1, 4.0]
  role: main
- kind: beam
  min: [6.1, 0.0, 3.4]
  max: [6.4, 9.1, 4.0]
  role: main
- kind: beam
  min: [0.0, 4.8, 3.4]
  max: [6.4, 5.1, 4.0]
  role: main
- kind: beam
  min: [2.6, 0.0, 3.7]
  max: [2.8, 9.1, 4.0]
  role: secondary
- kind: beam
  min: [4.8, 0.0, 3.7]
  max: [5.0, 9.1, 4.0]
  role: secondary
pipes:
- id: p1
  start: [6.4, 3.15, 0.65]
  end: [0.0, 1.25, 1.05]
  diameter: 0.1
