format: pipetool/scene-1
name: room_0038
cell: 0.1
room: [6.3, 8.6, 3.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.8]
- kind: column
  min: [0.0, 8.1, 0.0]
  max: [0.5, 8.6, 3.8]
- kind: column
  min: [0.0, 4.1, 0.0]
  max: [0.5, 4.6, 3.8]
- kind: column
  min: [5.8, 0.0, 0.0]
  max: [6.3, 0.5, 3.8]
- kind: column
  min: [5.8, 8.1, 0.0]
  max: [6.3, 8.6, 3.8]
- kind: column
  min: [5.8, 4.1, 0.0]
  max: [6.3, 4.6, 3.8]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [6.3, 0.3, 3.8]
  role: main
- kind: beam
  min: [0.0, 8.3, 3.0]
  max: [6.3, 8.6, 3.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.3, 8.6, 3.8]
  role: main
- kind: beam
  min: [6.0, 0.0, 3.0]
  max: [6.3, 8.6, 3.8]
  role: main
- kind: beam
  min: [0.0, 4.2, 3.0]
  max: [6.3, 4.5, 3.8]
  role: main
- kind: beam
  min: [2.6, 0.0, 3.4]
  max: [2.8, 8.6, 3.8]
  role: secondary
- kind: beam
  min: [5.2, 0.0, 3.4]
  max: [5.4, 8.6, 3.8]
  role: secondary
pipes:
- id: p1
  start: [6.3, 3.85, 1.75]
  end: [2.35, 8.6, 1.65]
  diameter: 0.1
